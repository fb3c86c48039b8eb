// Compiled with -mavx512f (this file only, see CMakeLists.txt and simd_kernels.hpp).
#include "simd_kernels.hpp"

#include <immintrin.h>
#include <sleef.h>

#include "simd_panel_product.hpp"

namespace c3to::siren {
namespace {

// 8 points x 2 registers of accumulators + 2 of A + 1 broadcast: 19 of the 32 zmm registers.
struct Avx512 {
  using reg = __m512;
  static constexpr int kWidth = 16;
  static constexpr int kPoints = 8;
  static reg zero() { return _mm512_setzero_ps(); }
  static reg load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, reg v) { _mm512_storeu_ps(p, v); }
  static reg broadcast(const float* p) { return _mm512_set1_ps(*p); }
  static reg fmadd(reg a, reg b, reg c) { return _mm512_fmadd_ps(a, b, c); }
  static reg add(reg a, reg b) { return _mm512_add_ps(a, b); }
  static reg mul(reg a, reg b) { return _mm512_mul_ps(a, b); }
  static reg set1(float x) { return _mm512_set1_ps(x); }
  static void sincos(reg x, reg* s, reg* c) {
    const Sleef___m512_2 sc = Sleef_sincosf16_u35avx512f(x);
    *s = sc.x;
    *c = sc.y;
  }
};

}  // namespace

const SimdKernels kAvx512Kernels = kernel_table<Avx512>("AVX-512");

}  // namespace c3to::siren
