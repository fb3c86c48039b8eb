#pragma once
// A plugin file's ELF header and program headers, checked before dlopen sees the file.
//
// glibc's loader trusts them: it maps every PT_LOAD segment's file range as it stands, and a
// segment that runs past the end of a truncated file is a SIGBUS inside dlopen (in
// _dl_map_segments), which no error handling can turn into a message. So the loader asks here
// first and reports what is wrong with the file instead.

#include <string>

namespace c3to::elf {

/// Why dlopen could not map the file at `path` on this host: empty, not ELF, another ELF class,
/// data encoding or machine than the host was compiled for, not a shared object (ET_DYN), or
/// program headers or a PT_LOAD segment that end past the end of the file. Empty when none of
/// these holds. The text does not name the file: the caller puts it in front.
std::string load_problem(const std::string& path);

}  // namespace c3to::elf
