#pragma once
// The fused SIREN evaluation's kernels, hand-vectorised for AVX2 + FMA, for AVX-512 and for
// AVX-512 with bf16 products: the dense products and the sine activations (SLEEF's vectorised
// sincos). Each instruction set's kernels live in their own file compiled for it
// (avx2_kernels.cpp, avx512_kernels.cpp, avx512_bf16_kernels.cpp), which holds
// nothing but intrinsics, SLEEF's C functions and templates of internal linkage
// (simd_panel_product.hpp): no inline C++ function the linker could pick for code that runs on a
// CPU without that instruction set. Use a table only when its *_available() says so.

namespace c3to::siren {

struct SimdKernels {
  const char* name;   ///< "AVX2", "AVX-512", "AVX-512 bf16"
  int rows_multiple;  ///< products and sine layers need their output dimension m in multiples of this
  int max_columns;    ///< products need their inner dimension k at most this

  /// Floats that `pack` writes for an m x k matrix (m * k; half of it for bf16 pairs).
  long (*packed_floats)(int m, int k);

  /// Copies the m x k column-major matrix `a` into `packed` (packed_floats(m, k) floats) as
  /// panels of 2 * rows_multiple rows (rows_multiple for the last one when needed), each panel
  /// the columns of contiguous rows: the product then reads A sequentially.
  void (*pack)(const float* a, int m, int k, float* packed);

  /// out = A * in for an m x k matrix A packed by `pack`, `in` k x n and `out` m x n column-major
  /// (one point per column). Every block of points (6 with AVX2, 8 with AVX-512) is one pass over A.
  void (*product)(const float* packed_a, int m, int k, const float* in, int n, float* out);

  /// The sine layer of m x n pre-activations z (column-major): x = omega * (z + bias) per column,
  /// h = sin(x) written over z, and, when `slope` is non-null, slope = omega * cos(x).
  void (*sine_layer)(float* z, const float* bias, float omega, int m, int n, float* slope);

  /// The float kernels of the same registers: this table itself, or AVX-512's for the bf16 one
  /// (for the layer on the coordinates, and for the fused trainer, which takes only the sines).
  const SimdKernels* float_kernels;
};

/// True when the CPU runs AVX2 and FMA (AVX-512F; AVX-512F and AVX512_BF16) instructions
/// (defined in siren_weights.cpp, which is compiled for the build's baseline).
bool avx2_available();
bool avx512_available();
bool avx512_bf16_available();

enum class FusedKernel;

/// The table `kernel` asks for: null for kPortable (or kAuto on a CPU without AVX2 + FMA).
/// Throws c3to::Error when the CPU lacks the instruction set asked for.
const SimdKernels* select_kernels(FusedKernel kernel);

extern const SimdKernels kAvx2Kernels;    // avx2_kernels.cpp
extern const SimdKernels kAvx512Kernels;  // avx512_kernels.cpp
extern const SimdKernels kAvx512Bf16Kernels;  // avx512_bf16_kernels.cpp

}  // namespace c3to::siren
