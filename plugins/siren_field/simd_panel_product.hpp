#pragma once
// The panel product and sine layer of simd_kernels.hpp, written once for a vector type V:
// struct V { using reg = ...; static constexpr int kWidth (floats per register), kPoints (points
// per pass); zero, load, store, broadcast, fmadd, add, mul, set1, sincos }. Included only by the
// per-instruction-set files; everything here has internal linkage.

namespace c3to::siren {
namespace {

// Rows [o0, o0 + C kWidth) of out = A * in for P points, from the panel holding those rows: P x C
// accumulators, one broadcast of `in` per point and column of A.
template <class V, int P, int C>
inline void product_rows(const float* panel, int m, int k, const float* in, int o0, float* out) {
  typename V::reg acc[P][C];
#pragma GCC unroll 16
  for (int p = 0; p < P; ++p)
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) acc[p][c] = V::zero();
  for (int i = 0; i < k; ++i) {
    typename V::reg a[C];
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) a[c] = V::load(panel + (static_cast<long>(i) * C + c) * V::kWidth);
#pragma GCC unroll 16
    for (int p = 0; p < P; ++p) {
      const typename V::reg s = V::broadcast(in + static_cast<long>(p) * k + i);
#pragma GCC unroll 4
      for (int c = 0; c < C; ++c) acc[p][c] = V::fmadd(s, a[c], acc[p][c]);
    }
  }
#pragma GCC unroll 16
  for (int p = 0; p < P; ++p)
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) V::store(out + static_cast<long>(p) * m + o0 + c * V::kWidth, acc[p][c]);
}

template <class V, int P>
void product_points(const float* a, int m, int k, const float* in, float* out) {
  int o = 0;
  for (; o + 2 * V::kWidth <= m; o += 2 * V::kWidth) product_rows<V, P, 2>(a + static_cast<long>(o) * k, m, k, in, o, out);
  for (; o < m; o += V::kWidth) product_rows<V, P, 1>(a + static_cast<long>(o) * k, m, k, in, o, out);
}

// The last r < kPoints points in one pass over A, not one pass each.
template <class V, int P>
void product_remainder(int r, const float* a, int m, int k, const float* in, float* out) {
  if constexpr (P > 0) {
    if (r == P) {
      product_points<V, P>(a, m, k, in, out);
    } else {
      product_remainder<V, P - 1>(r, a, m, k, in, out);
    }
  }
}

template <class V>
void pack(const float* a, int m, int k, float* packed) {
  for (int o = 0; o < m;) {
    const int width = o + 2 * V::kWidth <= m ? 2 * V::kWidth : V::kWidth;
    for (int i = 0; i < k; ++i)
      for (int r = 0; r < width; ++r) *packed++ = a[static_cast<long>(i) * m + o + r];
    o += width;
  }
}

template <class V>
void product(const float* a, int m, int k, const float* in, int n, float* out) {
  int j = 0;
  for (; j + V::kPoints <= n; j += V::kPoints) {
    product_points<V, V::kPoints>(a, m, k, in + static_cast<long>(j) * k, out + static_cast<long>(j) * m);
  }
  product_remainder<V, V::kPoints - 1>(n - j, a, m, k, in + static_cast<long>(j) * k, out + static_cast<long>(j) * m);
}

template <class V>
void sine_layer(float* z, const float* bias, float omega, int m, int n, float* slope) {
  const typename V::reg w = V::set1(omega);
  for (int j = 0; j < n; ++j) {
    for (int o = 0; o < m; o += V::kWidth) {
      const long at = static_cast<long>(j) * m + o;
      const typename V::reg x = V::mul(w, V::add(V::load(z + at), V::load(bias + o)));
      // sincos also without slopes: its sine differs from SLEEF's sin in the last bits, and
      // values must not depend on whether gradients were asked for.
      typename V::reg s, c;
      V::sincos(x, &s, &c);
      V::store(z + at, s);
      if (slope) V::store(slope + at, V::mul(w, c));
    }
  }
}

template <class V>
constexpr SimdKernels kernel_table(const char* name) {
  return SimdKernels{name, V::kWidth, &pack<V>, &product<V>, &sine_layer<V>};
}

}  // namespace
}  // namespace c3to::siren
