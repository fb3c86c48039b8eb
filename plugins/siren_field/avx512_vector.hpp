#pragma once
// The AVX-512F vector type of simd_panel_product.hpp, shared by the kernel files compiled for
// AVX-512 (avx512_kernels.cpp, avx512_bf16_kernels.cpp). Internal linkage only.

#include <immintrin.h>
#include <sleef.h>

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
}  // namespace c3to::siren
