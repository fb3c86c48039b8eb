#pragma once
// The two dense products of the fused SIREN evaluation, hand-vectorised for AVX2 + FMA. Plain
// pointers and no Eigen in this file's translation unit: only these functions are compiled for
// AVX2 (per-function target attributes), so nothing built for AVX2 can be picked by the linker
// for code that runs on a CPU without it. Call them only when avx2_available().

namespace c3to::siren {

/// True when the CPU runs AVX2 and FMA instructions.
bool avx2_available();

/// out[j*rows + o] = bias[o] + sum_i w[o*cols + i] * in[j*cols + i]   for j < n, o < rows.
/// `w` is row-major rows x cols; `in` and `out` hold one point per column (Eigen col-major).
/// Needs cols % 8 == 0.
void avx2_forward(const float* w, const float* bias, int rows, int cols, const float* in, int n, float* out);

/// out[j*cols + i] = sum_o w[o*cols + i] * in[j*rows + o]   for j < n, i < cols (W^T in).
/// Needs cols % 8 == 0.
void avx2_backward(const float* w, int rows, int cols, const float* in, int n, float* out);

}  // namespace c3to::siren
