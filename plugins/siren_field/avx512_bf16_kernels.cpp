// Compiled with -mavx512f -mavx512bf16 (this file only, see CMakeLists.txt and simd_kernels.hpp).
//
// The products take A and their inputs in bfloat16 (8 bits of mantissa, float's exponent) and
// accumulate in float: one vdpbf16ps multiplies and adds two columns of A per lane, twice the
// multiply-adds of a float FMA per instruction. A is rounded once, when packed; a layer's inputs
// (the sines, or the backward pass's vectors) are rounded as each block of points is read. The
// sines stay in float (avx512_vector.hpp).
#include "simd_kernels.hpp"

#include "avx512_vector.hpp"
#include "simd_panel_product.hpp"

#include <cstdint>
#include <cstring>

namespace c3to::siren {
namespace {

// Float to bfloat16, rounding to nearest even as vcvtne2ps2bf16 does (for the packing, done once).
std::uint32_t to_bf16(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits + 0x7fffu + ((bits >> 16) & 1u)) >> 16;
}

struct Bf16Pairs {
  using a_reg = __m512bh;
  using input = std::uint32_t;  // a pair of bfloat16: column 2i in the low half, 2i + 1 in the high
  static constexpr int kDepth = 2;
  // The inputs of a block of points live on the stack: 8 points x 2048 pairs, 64 KiB.
  static constexpr int kMaxPairs = 2048;
  static constexpr int kMaxColumns = 2 * kMaxPairs;

  static a_reg load_a(const float* p) { return reinterpret_cast<a_reg>(_mm512_loadu_si512(p)); }
  static a_reg broadcast(const input* p) { return reinterpret_cast<a_reg>(_mm512_set1_epi32(static_cast<int>(*p))); }
  static __m512 step(__m512 acc, a_reg a, a_reg s) { return _mm512_dpbf16_ps(acc, a, s); }

  // The pair of columns 2 step and 2 step + 1 of `row` (0 past the last column), as a float's bits.
  static float pack_step(const float* a, int m, int k, int row, int step) {
    const int c = 2 * step;
    const std::uint32_t low = to_bf16(a[static_cast<long>(c) * m + row]);
    const std::uint32_t high = c + 1 < k ? to_bf16(a[static_cast<long>(c + 1) * m + row]) : 0u;
    const std::uint32_t pair = low | (high << 16);
    float word;
    std::memcpy(&word, &pair, sizeof word);
    return word;
  }

  // A block's inputs rounded to bfloat16 pairs, point after point (ceil(k / 2) pairs each).
  struct Inputs {
    const input* read(const float* in, int k, int points) {
      const int pairs = (k + 1) / 2;
      for (int p = 0; p < points; ++p) {
        const float* x = in + static_cast<long>(p) * k;
        std::uint32_t* to = words + p * pairs;
        for (int c = 0; c < k; c += 32) {
          const int left = k - c;
          const __mmask16 low = left >= 16 ? 0xffff : static_cast<__mmask16>((1u << left) - 1u);
          const __mmask16 high = left >= 32 ? 0xffff : left <= 16 ? 0 : static_cast<__mmask16>((1u << (left - 16)) - 1u);
          const __m512bh b = _mm512_cvtne2ps_pbh(_mm512_maskz_loadu_ps(high, x + c + 16), _mm512_maskz_loadu_ps(low, x + c));
          const int stored = left >= 32 ? 16 : (left + 1) / 2;
          _mm512_mask_storeu_epi32(to + c / 2, static_cast<__mmask16>((1u << stored) - 1u), reinterpret_cast<__m512i>(b));
        }
      }
      return words;
    }
    alignas(64) std::uint32_t words[Avx512::kPoints * kMaxPairs];
  };
};

}  // namespace

const SimdKernels kAvx512Bf16Kernels = kernel_table<Avx512, Bf16Pairs>("AVX-512 bf16", &kAvx512Kernels);

}  // namespace c3to::siren
