// Compiled with -mavx2 -mfma (this file only, see CMakeLists.txt).
#include "avx2_kernels.hpp"

#include <immintrin.h>
#include <sleef.h>

namespace c3to::siren {

namespace {

// Rows [o0, o0 + 8 C) of out = A * in for P points, from the panel of A holding those rows
// (k columns of 8 C floats, contiguous): P x C accumulators, one broadcast of `in` per point and
// column. P <= 6 with C = 2 keeps all of them in the 16 ymm registers.
template <int P, int C>
inline void product_rows(const float* panel, int m, int k, const float* in, int o0, float* out) {
  __m256 acc[P][C];
#pragma GCC unroll 8
  for (int p = 0; p < P; ++p)
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) acc[p][c] = _mm256_setzero_ps();
  for (int i = 0; i < k; ++i) {
    __m256 av[C];
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) av[c] = _mm256_loadu_ps(panel + static_cast<long>(i) * 8 * C + 8 * c);
#pragma GCC unroll 8
    for (int p = 0; p < P; ++p) {
      const __m256 s = _mm256_broadcast_ss(in + static_cast<long>(p) * k + i);
#pragma GCC unroll 4
      for (int c = 0; c < C; ++c) acc[p][c] = _mm256_fmadd_ps(s, av[c], acc[p][c]);
    }
  }
#pragma GCC unroll 8
  for (int p = 0; p < P; ++p)
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) _mm256_storeu_ps(out + static_cast<long>(p) * m + o0 + 8 * c, acc[p][c]);
}

template <int P>
void product_points(const float* a, int m, int k, const float* in, float* out) {
  int o = 0;
  for (; o + 16 <= m; o += 16) product_rows<P, 2>(a + static_cast<long>(o) * k, m, k, in, o, out);
  for (; o < m; o += 8) product_rows<P, 1>(a + static_cast<long>(o) * k, m, k, in, o, out);
}

}  // namespace

void pack_panels(const float* a, int m, int k, float* packed) {
  for (int o = 0; o < m;) {
    const int width = o + 16 <= m ? 16 : 8;
    for (int i = 0; i < k; ++i)
      for (int r = 0; r < width; ++r) *packed++ = a[static_cast<long>(i) * m + o + r];
    o += width;
  }
}

void avx2_product(const float* a, int m, int k, const float* in, int n, float* out) {
  constexpr int kPoints = 6;
  int j = 0;
  for (; j + kPoints <= n; j += kPoints) {
    product_points<kPoints>(a, m, k, in + static_cast<long>(j) * k, out + static_cast<long>(j) * m);
  }
  in += static_cast<long>(j) * k;
  out += static_cast<long>(j) * m;
  switch (n - j) {  // the remaining points in one pass over A, not one pass each
    case 5: product_points<5>(a, m, k, in, out); break;
    case 4: product_points<4>(a, m, k, in, out); break;
    case 3: product_points<3>(a, m, k, in, out); break;
    case 2: product_points<2>(a, m, k, in, out); break;
    case 1: product_points<1>(a, m, k, in, out); break;
    default: break;
  }
}

void avx2_sine_layer(float* z, const float* bias, float omega, int m, int n, float* slope) {
  const __m256 w = _mm256_set1_ps(omega);
  for (int j = 0; j < n; ++j) {
    for (int o = 0; o < m; o += 8) {
      const long at = static_cast<long>(j) * m + o;
      const __m256 x = _mm256_mul_ps(w, _mm256_add_ps(_mm256_loadu_ps(z + at), _mm256_loadu_ps(bias + o)));
      // sincos also without slopes: its sine differs from Sleef_sinf8's in the last bits, and
      // values must not depend on whether gradients were asked for.
      const Sleef___m256_2 sc = Sleef_sincosf8_u35avx2(x);
      _mm256_storeu_ps(z + at, sc.x);
      if (slope) _mm256_storeu_ps(slope + at, _mm256_mul_ps(w, sc.y));
    }
  }
}

}  // namespace c3to::siren
