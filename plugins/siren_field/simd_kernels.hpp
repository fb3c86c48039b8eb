#pragma once
// The fused SIREN evaluation's kernels, hand-vectorised for AVX2 + FMA and for AVX-512: the dense
// products and the sine activations (SLEEF's vectorised sincos). Each instruction set's kernels
// live in their own file compiled for it (avx2_kernels.cpp, avx512_kernels.cpp), which holds
// nothing but intrinsics, SLEEF's C functions and templates of internal linkage
// (simd_panel_product.hpp): no inline C++ function the linker could pick for code that runs on a
// CPU without that instruction set. Use a table only when its *_available() says so.

namespace c3to::siren {

struct SimdKernels {
  const char* name;   ///< "AVX2", "AVX-512"
  int rows_multiple;  ///< products and sine layers need their output dimension m in multiples of this

  /// Copies the m x k column-major matrix `a` into `packed` (m * k floats) as panels of
  /// 2 * rows_multiple rows (rows_multiple for the last one when needed), each panel k columns of
  /// contiguous rows: the product then reads A sequentially.
  void (*pack)(const float* a, int m, int k, float* packed);

  /// out = A * in for an m x k matrix A packed by `pack`, `in` k x n and `out` m x n column-major
  /// (one point per column). Every block of points (6 with AVX2, 8 with AVX-512) is one pass over A.
  void (*product)(const float* packed_a, int m, int k, const float* in, int n, float* out);

  /// The sine layer of m x n pre-activations z (column-major): x = omega * (z + bias) per column,
  /// h = sin(x) written over z, and, when `slope` is non-null, slope = omega * cos(x).
  void (*sine_layer)(float* z, const float* bias, float omega, int m, int n, float* slope);
};

/// True when the CPU runs AVX2 and FMA (AVX-512F) instructions (defined in siren_weights.cpp,
/// which is compiled for the build's baseline).
bool avx2_available();
bool avx512_available();

enum class FusedKernel;

/// The table `kernel` asks for: null for kPortable (or kAuto on a CPU without AVX2 + FMA).
/// Throws c3to::Error when the CPU lacks the instruction set asked for.
const SimdKernels* select_kernels(FusedKernel kernel);

extern const SimdKernels kAvx2Kernels;    // avx2_kernels.cpp
extern const SimdKernels kAvx512Kernels;  // avx512_kernels.cpp

}  // namespace c3to::siren
