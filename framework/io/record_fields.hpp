#pragma once
// Internal: binary record fields (a type, a byte size, an offset) shared by the PCD and PLY
// readers, read with memcpy so that unaligned data is fine.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace c3to::io::detail {

enum class ScalarKind { kSigned, kUnsigned, kFloat };

/// Reads one scalar of `kind` and `size` bytes (1, 2, 4, 8; floats 4 or 8) at `p`, swapping
/// bytes when `swap` (big-endian data on this little-endian host).
inline double read_scalar(const char* p, ScalarKind kind, int size, bool swap) {
  unsigned char b[8];
  std::memcpy(b, p, static_cast<std::size_t>(size));
  if (swap) {
    for (int i = 0; i < size / 2; ++i) {
      const unsigned char t = b[i];
      b[i] = b[size - 1 - i];
      b[size - 1 - i] = t;
    }
  }
  switch (kind) {
    case ScalarKind::kFloat:
      if (size == 4) { float v; std::memcpy(&v, b, 4); return v; }
      { double v; std::memcpy(&v, b, 8); return v; }
    case ScalarKind::kSigned:
      switch (size) {
        case 1: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
        case 2: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
        case 4: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
        default: { std::int64_t v; std::memcpy(&v, b, 8); return static_cast<double>(v); }
      }
    case ScalarKind::kUnsigned:
      switch (size) {
        case 1: { std::uint8_t v; std::memcpy(&v, b, 1); return v; }
        case 2: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
        case 4: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
        default: { std::uint64_t v; std::memcpy(&v, b, 8); return static_cast<double>(v); }
      }
  }
  return 0.0;
}

}  // namespace c3to::io::detail
