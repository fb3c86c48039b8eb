#include "blas_info.hpp"

extern "C" {  // Debian's cblas.h (an alternatives link) may lack the C++ guard
#include <cblas.h>
}
#include <dlfcn.h>

namespace c3to::siren {

std::string blas_description() {
  // OpenBLAS names itself and the kernels it picked (OPENBLAS_CORETYPE overrides the choice).
  using Text = char* (*)();
  const auto config = reinterpret_cast<Text>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
  const auto core = reinterpret_cast<Text>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  if (config) return std::string(config()) + (core ? std::string(" (core ") + core() + ")" : std::string());
  // Any other BLAS: the file that provides cblas_sgemm.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&cblas_sgemm), &info) != 0 && info.dli_fname) return info.dli_fname;
  return "unknown BLAS";
}

void set_blas_threads(int threads) {
  using SetThreads = void (*)(int);
  if (const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(threads);
}

}  // namespace c3to::siren
