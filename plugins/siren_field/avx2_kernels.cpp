// Compiled with -mavx2 -mfma (this file only, see CMakeLists.txt and simd_kernels.hpp).
#include "simd_kernels.hpp"

#include <immintrin.h>
#include <sleef.h>

#include "simd_panel_product.hpp"

namespace c3to::siren {
namespace {

// 6 points x 2 registers of accumulators + 2 of A + 1 broadcast fit the 16 ymm registers.
struct Avx2 {
  using reg = __m256;
  static constexpr int kWidth = 8;
  static constexpr int kPoints = 6;
  static reg zero() { return _mm256_setzero_ps(); }
  static reg load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, reg v) { _mm256_storeu_ps(p, v); }
  static reg broadcast(const float* p) { return _mm256_broadcast_ss(p); }
  static reg fmadd(reg a, reg b, reg c) { return _mm256_fmadd_ps(a, b, c); }
  static reg add(reg a, reg b) { return _mm256_add_ps(a, b); }
  static reg mul(reg a, reg b) { return _mm256_mul_ps(a, b); }
  static reg set1(float x) { return _mm256_set1_ps(x); }
  static void sincos(reg x, reg* s, reg* c) {
    const Sleef___m256_2 sc = Sleef_sincosf8_u35avx2(x);
    *s = sc.x;
    *c = sc.y;
  }
};

}  // namespace

const SimdKernels kAvx2Kernels = kernel_table<Avx2>("AVX2", &kAvx2Kernels);

}  // namespace c3to::siren
