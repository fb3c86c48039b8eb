// libFuzzer entry point for the hand-written readers, built by scripts/fuzz.sh. The environment
// variable C3TO_FUZZ_TARGET picks the reader: pcd, ply, xyz, bz2 (bzip2 + XYZ), csv or yaml. A c3to::Error is the expected answer to bad input; anything else (another
// exception, a crash, a sanitizer report, a hang) is a bug.

#include "c3to/error.hpp"
#include "c3to/io.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {
int target_index() {
  const char* name = std::getenv("C3TO_FUZZ_TARGET");
  const std::string t = name ? name : "";
  const char* names[] = {"pcd", "ply", "xyz", "bz2", "csv", "yaml"};
  for (int i = 0; i < 6; ++i)
    if (t == names[i]) return i;
  std::abort();  // the script always sets a known target
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const int target = target_index();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    switch (target) {
      case 0: c3to::io::parse_pcd(bytes, "fuzz.pcd"); break;
      case 1: c3to::io::parse_ply(bytes, "fuzz.ply"); break;
      case 2: c3to::io::parse_xyz(bytes, "fuzz.xyz"); break;
      case 3: c3to::io::parse_xyz(c3to::io::decompress_bz2(bytes, "fuzz.bz2", 1 << 24), "fuzz.xyz.bz2"); break;
      case 4: c3to::io::parse_path_csv(bytes, "fuzz.csv"); break;
      case 5: c3to::io::parse_path_yaml(bytes, "fuzz.yaml"); break;
    }
  } catch (const c3to::Error&) {
  }
  return 0;
}
