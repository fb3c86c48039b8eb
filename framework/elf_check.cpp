#include "elf_check.hpp"

#include <elf.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <type_traits>
#include <vector>

namespace c3to::elf {

namespace {

// Everything is compared with what this host was compiled for: a plugin has to match the process
// that dlopens it, not merely be a valid ELF file.
constexpr bool kHost64 = sizeof(void*) == 8;
using Ehdr = std::conditional_t<kHost64, Elf64_Ehdr, Elf32_Ehdr>;
using Phdr = std::conditional_t<kHost64, Elf64_Phdr, Elf32_Phdr>;
constexpr unsigned char kHostClass = kHost64 ? ELFCLASS64 : ELFCLASS32;

#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr unsigned char kHostData = ELFDATA2LSB;
#else
constexpr unsigned char kHostData = ELFDATA2MSB;
#endif

#if defined(__x86_64__)
constexpr unsigned kHostMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr unsigned kHostMachine = EM_AARCH64;
#elif defined(__i386__)
constexpr unsigned kHostMachine = EM_386;
#elif defined(__arm__)
constexpr unsigned kHostMachine = EM_ARM;
#elif defined(__riscv)
constexpr unsigned kHostMachine = EM_RISCV;
#elif defined(__powerpc64__)
constexpr unsigned kHostMachine = EM_PPC64;
#elif defined(__powerpc__)
constexpr unsigned kHostMachine = EM_PPC;
#elif defined(__s390__)
constexpr unsigned kHostMachine = EM_S390;
#elif defined(__mips__)
constexpr unsigned kHostMachine = EM_MIPS;
#else
// A host this list does not know: the machine is left to dlopen, which refuses a wrong one with
// a message (a wrong machine is not a crash, only a less specific error).
constexpr unsigned kHostMachine = EM_NONE;
#endif

std::string machine_name(unsigned machine) {
  switch (machine) {
    case EM_X86_64: return "x86_64";
    case EM_AARCH64: return "aarch64";
    case EM_386: return "i386";
    case EM_ARM: return "arm";
    case EM_RISCV: return "riscv";
    case EM_PPC64: return "ppc64";
    case EM_PPC: return "ppc";
    case EM_S390: return "s390";
    case EM_MIPS: return "mips";
    case EM_SPARCV9: return "sparcv9";
    default: return "ELF machine " + std::to_string(machine);
  }
}

std::string class_name(unsigned char elf_class) {
  if (elf_class == ELFCLASS32) return "32-bit (ELFCLASS32)";
  if (elf_class == ELFCLASS64) return "64-bit (ELFCLASS64)";
  return "ELF class " + std::to_string(elf_class);
}

std::string data_name(unsigned char data) {
  if (data == ELFDATA2LSB) return "little-endian (ELFDATA2LSB)";
  if (data == ELFDATA2MSB) return "big-endian (ELFDATA2MSB)";
  return "ELF data encoding " + std::to_string(data);
}

std::string type_problem(unsigned type) {
  switch (type) {
    case ET_EXEC: return "an executable (ELF type ET_EXEC), not a shared object; build the plugin as a MODULE library";
    case ET_REL: return "an object file (ELF type ET_REL), not a shared object; link it with -shared";
    case ET_CORE: return "a core dump (ELF type ET_CORE), not a shared object";
    default: return "of ELF type " + std::to_string(type) + ", not a shared object (ET_DYN)";
  }
}

std::string bytes(std::uint64_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

}  // namespace

std::string load_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::string("cannot be opened for reading: ") + std::strerror(errno);
  const std::streamoff end = in.tellg();
  if (end < 0) return "cannot be read: its size is unknown";
  const std::uint64_t size = static_cast<std::uint64_t>(end);
  if (size == 0) return "the file is empty (0 bytes), not a shared object";
  in.seekg(0);

  Ehdr header{};
  in.read(reinterpret_cast<char*>(&header), static_cast<std::streamsize>(std::min<std::uint64_t>(size, sizeof header)));
  if (!in) return "cannot be read";
  const unsigned char* ident = header.e_ident;
  if (size < SELFMAG || std::memcmp(ident, ELFMAG, SELFMAG) != 0) {
    return "not an ELF file: it does not start with the ELF magic bytes 7f 45 4c 46";
  }
  // The class and data encoding decide how every later field is laid out: past a mismatch
  // nothing else in the header can be read, so they are checked first.
  if (size < EI_NIDENT) return "truncated: the ELF identification needs " + bytes(EI_NIDENT) + ", the file has " + bytes(size);
  if (ident[EI_CLASS] != kHostClass) {
    return "built for " + class_name(ident[EI_CLASS]) + ", this host is " + class_name(kHostClass);
  }
  if (ident[EI_DATA] != kHostData) {
    return "built for " + data_name(ident[EI_DATA]) + ", this host is " + data_name(kHostData);
  }
  if (ident[EI_VERSION] != EV_CURRENT) {
    return "has ELF version " + std::to_string(ident[EI_VERSION]) + ", expected " + std::to_string(EV_CURRENT);
  }
  if (size < sizeof header) {
    return "truncated: the ELF header needs " + bytes(sizeof header) + ", the file has " + bytes(size);
  }
  if (kHostMachine != EM_NONE && header.e_machine != kHostMachine) {
    return "built for " + machine_name(header.e_machine) + ", this host is " + machine_name(kHostMachine);
  }
  if (header.e_type != ET_DYN) return type_problem(header.e_type);
  if (header.e_phentsize != sizeof(Phdr)) {
    return "its program header entries have " + bytes(header.e_phentsize) + ", expected " + bytes(sizeof(Phdr));
  }

  // e_phnum is 16 bits, so the table's length cannot overflow; its offset can be anything.
  const std::uint64_t table = std::uint64_t{header.e_phnum} * sizeof(Phdr);
  if (header.e_phoff > size || table > size - header.e_phoff) {
    const std::uint64_t table_end = header.e_phoff > std::numeric_limits<std::uint64_t>::max() - table
                                        ? std::numeric_limits<std::uint64_t>::max()
                                        : header.e_phoff + table;
    return "truncated: the program headers end at byte " + std::to_string(table_end) + ", the file has " + bytes(size);
  }
  std::vector<Phdr> segments(header.e_phnum);
  in.seekg(static_cast<std::streamoff>(header.e_phoff));
  in.read(reinterpret_cast<char*>(segments.data()), static_cast<std::streamsize>(table));
  if (!in) return "cannot be read (its program headers)";

  // The segment that ends last says how long the file must be, so that is the one reported.
  std::size_t loads = 0;
  std::uint64_t furthest = 0;
  for (const Phdr& segment : segments) {
    if (segment.p_type != PT_LOAD) continue;
    ++loads;
    if (segment.p_offset > std::numeric_limits<std::uint64_t>::max() - segment.p_filesz) {
      return "corrupt: a PT_LOAD segment at byte " + std::to_string(segment.p_offset) + " claims " +
             bytes(segment.p_filesz) + ", past any file";
    }
    furthest = std::max<std::uint64_t>(furthest, segment.p_offset + segment.p_filesz);
  }
  if (loads == 0) return "has no PT_LOAD segment: there is nothing to map";
  if (furthest > size) {
    return "truncated: PT_LOAD segment ends at byte " + std::to_string(furthest) + ", the file has " + bytes(size);
  }
  return "";
}

}  // namespace c3to::elf
