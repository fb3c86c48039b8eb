// Compiled with -mavx512f (this file only, see CMakeLists.txt and simd_kernels.hpp).
#include "simd_kernels.hpp"

#include "avx512_vector.hpp"
#include "simd_panel_product.hpp"

namespace c3to::siren {

const SimdKernels kAvx512Kernels = kernel_table<Avx512>("AVX-512", &kAvx512Kernels);

}  // namespace c3to::siren
