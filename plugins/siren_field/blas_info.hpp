#pragma once
// Which BLAS serves the products of both trainers (libtorch's and the fused one's): Debian
// resolves libblas.so.3 through its alternatives system, so the library is only known at run
// time.

#include <string>

namespace c3to::siren {

/// E.g. "OpenBLAS 0.3.21 DYNAMIC_ARCH NO_AFFINITY Zen MAX_THREADS=64 (core Haswell)" or
/// "/usr/lib/x86_64-linux-gnu/atlas/libblas.so.3" for a BLAS that does not describe itself.
std::string blas_description();

/// Limits the BLAS's own threads (OpenBLAS's pthread build starts one per core by default; the
/// trainer is meant to use `threads` cores). A no-op for a single-threaded BLAS.
void set_blas_threads(int threads);

}  // namespace c3to::siren
