#include "avx2_kernels.hpp"

#include <immintrin.h>

namespace c3to::siren {

bool avx2_available() {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

namespace {

#define C3TO_AVX2 __attribute__((target("avx2,fma")))

C3TO_AVX2 inline float horizontal_sum(__m256 v) {
  const __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  const __m128 t = _mm_add_ps(s, _mm_movehl_ps(s, s));
  return _mm_cvtss_f32(_mm_add_ss(t, _mm_shuffle_ps(t, t, 1)));
}

// P points x O outputs of the forward product, each a dot product over cols.
template <int P, int O>
C3TO_AVX2 void forward_block(const float* w, const float* bias, int rows, int cols, const float* in, int j0, int o0,
                             float* out) {
  __m256 acc[P][O];
  for (int p = 0; p < P; ++p)
    for (int o = 0; o < O; ++o) acc[p][o] = _mm256_setzero_ps();
  for (int k = 0; k < cols; k += 8) {
    __m256 wv[O];
    for (int o = 0; o < O; ++o) wv[o] = _mm256_loadu_ps(w + static_cast<long>(o0 + o) * cols + k);
    for (int p = 0; p < P; ++p) {
      const __m256 x = _mm256_loadu_ps(in + static_cast<long>(j0 + p) * cols + k);
      for (int o = 0; o < O; ++o) acc[p][o] = _mm256_fmadd_ps(x, wv[o], acc[p][o]);
    }
  }
  for (int p = 0; p < P; ++p)
    for (int o = 0; o < O; ++o) out[static_cast<long>(j0 + p) * rows + o0 + o] = bias[o0 + o] + horizontal_sum(acc[p][o]);
}

template <int P>
C3TO_AVX2 void forward_points(const float* w, const float* bias, int rows, int cols, const float* in, int j0, float* out) {
  int o = 0;
  for (; o + 3 <= rows; o += 3) forward_block<P, 3>(w, bias, rows, cols, in, j0, o, out);
  for (; o < rows; ++o) forward_block<P, 1>(w, bias, rows, cols, in, j0, o, out);
}

// P points x C chunks of 8 inputs of the backward product, accumulated over the rows.
template <int P, int C>
C3TO_AVX2 void backward_block(const float* w, int rows, int cols, const float* in, int j0, int i0, float* out) {
  __m256 acc[P][C];
  for (int p = 0; p < P; ++p)
    for (int c = 0; c < C; ++c) acc[p][c] = _mm256_setzero_ps();
  for (int o = 0; o < rows; ++o) {
    __m256 wv[C];
    for (int c = 0; c < C; ++c) wv[c] = _mm256_loadu_ps(w + static_cast<long>(o) * cols + i0 + 8 * c);
    for (int p = 0; p < P; ++p) {
      const __m256 s = _mm256_broadcast_ss(in + static_cast<long>(j0 + p) * rows + o);
      for (int c = 0; c < C; ++c) acc[p][c] = _mm256_fmadd_ps(s, wv[c], acc[p][c]);
    }
  }
  for (int p = 0; p < P; ++p)
    for (int c = 0; c < C; ++c) _mm256_storeu_ps(out + static_cast<long>(j0 + p) * cols + i0 + 8 * c, acc[p][c]);
}

template <int P>
C3TO_AVX2 void backward_points(const float* w, int rows, int cols, const float* in, int j0, float* out) {
  int i = 0;
  for (; i + 24 <= cols; i += 24) backward_block<P, 3>(w, rows, cols, in, j0, i, out);
  for (; i < cols; i += 8) backward_block<P, 1>(w, rows, cols, in, j0, i, out);
}

}  // namespace

C3TO_AVX2 void avx2_forward(const float* w, const float* bias, int rows, int cols, const float* in, int n, float* out) {
  int j = 0;
  for (; j + 4 <= n; j += 4) forward_points<4>(w, bias, rows, cols, in, j, out);
  for (; j < n; ++j) forward_points<1>(w, bias, rows, cols, in, j, out);
}

C3TO_AVX2 void avx2_backward(const float* w, int rows, int cols, const float* in, int n, float* out) {
  int j = 0;
  for (; j + 4 <= n; j += 4) backward_points<4>(w, rows, cols, in, j, out);
  for (; j < n; ++j) backward_points<1>(w, rows, cols, in, j, out);
}

}  // namespace c3to::siren
