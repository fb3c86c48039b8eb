# siren_field: the neural SIREN distance field (libtorch 1.13 CPU, nanoflann, SLEEF).
if(NOT C3TO_WITH_TORCH)
  return()
endif()
find_package(Torch REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
# The fused trainer's products: whichever libblas.so.3 Debian's alternatives pick (the one
# libtorch uses too; scripts/install-deps.sh installs OpenBLAS).
set(BLA_VENDOR Generic)  # libblas.so alone: the alternatives decide which BLAS it is
find_package(BLAS REQUIRED)

# The plugin's core as a static library, so that the benchmarks can time the trainer directly.
# Only torch_model.cpp and siren_trainer.cpp include libtorch headers (they compile slowly).
add_library(c3to_siren_core STATIC
  siren_weights.cpp
  weight_changes.cpp
  avx2_kernels.cpp
  avx512_kernels.cpp
  avx512_bf16_kernels.cpp
  siren_snapshot.cpp
  observed_cells.cpp
  training_samples.cpp
  blas_info.cpp
  adamw.cpp
  fused_trainer.cpp
  torch_model.cpp
  siren_trainer.cpp
  siren_config.cpp
  initial_snapshot.cpp
  sample_source.cpp
  network_box.cpp
  training_worker.cpp
  snapshot_publisher.cpp)
target_include_directories(c3to_siren_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c3to_siren_core PUBLIC c3to_api PRIVATE ${TORCH_LIBRARIES} PkgConfig::SLEEF ${BLAS_LIBRARIES} ${CMAKE_DL_LIBS})
# The only files built for AVX2 + FMA, for AVX-512F and for AVX-512F + AVX512_BF16: intrinsics, SLEEF's C functions and
# internal templates (see simd_kernels.hpp); the rest of the plugin stays at the build's baseline
# and picks a kernel table at run time.
set_source_files_properties(avx2_kernels.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
set_source_files_properties(avx512_kernels.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
set_source_files_properties(avx512_bf16_kernels.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bf16")
set_target_properties(c3to_siren_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

c3to_add_plugin(siren_field SOURCES siren_field.cpp model_inspector.cpp LIBRARIES c3to_siren_core spdlog::spdlog ${TORCH_LIBRARIES})
