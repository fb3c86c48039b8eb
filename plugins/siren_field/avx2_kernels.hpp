#pragma once
// The fused SIREN evaluation's kernels, hand-vectorised for AVX2 + FMA: the dense products and
// the sine activations (SLEEF's vectorised sincos). Plain pointers, no Eigen and no C++ library
// headers in avx2_kernels.cpp: that file alone is compiled for AVX2, and it holds no inline C++
// function the linker could pick for code that runs on a CPU without AVX2. Call the kernels
// only when avx2_available().

namespace c3to::siren {

/// True when the CPU runs AVX2 and FMA instructions (defined in siren_weights.cpp, which is
/// compiled for the build's baseline).
bool avx2_available();

/// Copies the m x k column-major matrix `a` into `packed` (m * k floats) as panels of 16 rows
/// (8 for the last when m % 16 == 8), each panel k columns of contiguous rows. Needs m % 8 == 0.
void pack_panels(const float* a, int m, int k, float* packed);

/// out = A * in for an m x k matrix A in the panel layout of pack_panels, `in` k x n and `out`
/// m x n column-major (one point per column). Needs m % 8 == 0. Every block of up to 6 points
/// is one sequential pass over A.
void avx2_product(const float* packed_a, int m, int k, const float* in, int n, float* out);

/// The sine layer of m x n pre-activations z (column-major): x = omega * (z + bias) per column,
/// h = sin(x) written over z, and, when `slope` is non-null, slope = omega * cos(x) (the
/// derivative the backward pass needs). Needs m % 8 == 0.
void avx2_sine_layer(float* z, const float* bias, float omega, int m, int n, float* slope);

}  // namespace c3to::siren
