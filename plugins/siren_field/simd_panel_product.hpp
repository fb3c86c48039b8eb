#pragma once
// The panel product and sine layer of simd_kernels.hpp, written once for a vector type V:
// struct V { using reg = ...; static constexpr int kWidth (floats per register), kPoints (points
// per pass); zero, load, store, broadcast, fmadd, add, mul, set1, sincos }, and for a way M of
// multiplying (FloatProducts below, or bf16 pairs in avx512_bf16_kernels.cpp). Included only by
// the per-instruction-set files; everything here has internal linkage.

#include <climits>

namespace c3to::siren {
namespace {

// Products in V's own floats: one column of A and one input per step, fused multiply-adds.
template <class V>
struct FloatProducts {
  using a_reg = typename V::reg;
  using input = float;
  static constexpr int kDepth = 1;               // columns of A per step
  static constexpr int kMaxColumns = INT_MAX;    // any k
  static a_reg load_a(const float* p) { return V::load(p); }
  static a_reg broadcast(const input* p) { return V::broadcast(p); }
  static typename V::reg step(typename V::reg acc, a_reg a, a_reg s) { return V::fmadd(s, a, acc); }
  // The packed float of `row` at `step` of the column-major m x k matrix a.
  static float pack_step(const float* a, int m, int /*k*/, int row, int step) {
    return a[static_cast<long>(step) * m + row];
  }
  // The inputs of `points` points as the steps read them: the k x n column-major input itself.
  struct Inputs {
    const input* read(const float* in, int /*k*/, int /*points*/) { return in; }
  };
};

// Rows [o0, o0 + C kWidth) of out = A * in for P points, from the panel holding those rows: P x C
// accumulators, one broadcast of `in` per point and step of A.
template <class V, class M, int P, int C>
inline void product_rows(const float* panel, int m, int steps, const typename M::input* in, int o0, float* out) {
  typename V::reg acc[P][C];
#pragma GCC unroll 16
  for (int p = 0; p < P; ++p)
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) acc[p][c] = V::zero();
  for (int i = 0; i < steps; ++i) {
    typename M::a_reg a[C];
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) a[c] = M::load_a(panel + (static_cast<long>(i) * C + c) * V::kWidth);
#pragma GCC unroll 16
    for (int p = 0; p < P; ++p) {
      const typename M::a_reg s = M::broadcast(in + static_cast<long>(p) * steps + i);
#pragma GCC unroll 4
      for (int c = 0; c < C; ++c) acc[p][c] = M::step(acc[p][c], a[c], s);
    }
  }
#pragma GCC unroll 16
  for (int p = 0; p < P; ++p)
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) V::store(out + static_cast<long>(p) * m + o0 + c * V::kWidth, acc[p][c]);
}

template <class V, class M, int P>
void product_points(const float* a, int m, int steps, const typename M::input* in, float* out) {
  int o = 0;
  for (; o + 2 * V::kWidth <= m; o += 2 * V::kWidth) {
    product_rows<V, M, P, 2>(a + static_cast<long>(o) * steps, m, steps, in, o, out);
  }
  for (; o < m; o += V::kWidth) product_rows<V, M, P, 1>(a + static_cast<long>(o) * steps, m, steps, in, o, out);
}

// The last r < kPoints points in one pass over A, not one pass each.
template <class V, class M, int P>
void product_remainder(int r, const float* a, int m, int steps, const typename M::input* in, float* out) {
  if constexpr (P > 0) {
    if (r == P) {
      product_points<V, M, P>(a, m, steps, in, out);
    } else {
      product_remainder<V, M, P - 1>(r, a, m, steps, in, out);
    }
  }
}

template <class M>
constexpr int steps_of(int k) {
  return (k + M::kDepth - 1) / M::kDepth;
}

template <class M>
long packed_floats(int m, int k) {
  return static_cast<long>(m) * steps_of<M>(k);
}

template <class V, class M>
void pack(const float* a, int m, int k, float* packed) {
  const int steps = steps_of<M>(k);
  for (int o = 0; o < m;) {
    const int width = o + 2 * V::kWidth <= m ? 2 * V::kWidth : V::kWidth;
    for (int i = 0; i < steps; ++i)
      for (int r = 0; r < width; ++r) *packed++ = M::pack_step(a, m, k, o + r, i);
    o += width;
  }
}

template <class V, class M>
void product(const float* a, int m, int k, const float* in, int n, float* out) {
  const int steps = steps_of<M>(k);
  typename M::Inputs inputs;
  int j = 0;
  for (; j + V::kPoints <= n; j += V::kPoints) {
    const typename M::input* x = inputs.read(in + static_cast<long>(j) * k, k, V::kPoints);
    product_points<V, M, V::kPoints>(a, m, steps, x, out + static_cast<long>(j) * m);
  }
  if (j == n) return;
  const typename M::input* x = inputs.read(in + static_cast<long>(j) * k, k, n - j);
  product_remainder<V, M, V::kPoints - 1>(n - j, a, m, steps, x, out + static_cast<long>(j) * m);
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

template <class V, class M = FloatProducts<V>>
constexpr SimdKernels kernel_table(const char* name, const SimdKernels* float_kernels) {
  return SimdKernels{name,        V::kWidth,      M::kMaxColumns, &packed_floats<M>, &pack<V, M>,
                     &product<V, M>, &sine_layer<V>, float_kernels};
}

}  // namespace
}  // namespace c3to::siren
