cmake_minimum_required(VERSION 3.20)
project(c3to VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(C3TO_WITH_TORCH "Build the neural SIREN field plugin (needs libtorch)" ON)
option(C3TO_WITH_ROS "Build the ROS 1 nodes and c3to replay (apps/ros/), when ROS 1 Noetic is found" ON)
option(C3TO_NATIVE "Compile for this machine's CPU (-march=native); plugins must match the host" OFF)
option(C3TO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(C3TO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
set(C3TO_SANITIZE "" CACHE STRING "Sanitizers for the whole build: '', 'address,undefined' or 'thread'")

# ccache (installed by scripts/install-deps.sh) makes rebuilds in a second build tree, or after a
# branch switch, cheap on a 2-core machine.
find_program(C3TO_CCACHE ccache)
if(C3TO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${C3TO_CCACHE})
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# The build tree mirrors the install tree, so that bin/c3to finds ../lib/c3to/plugins in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(C3TO_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/c3to/plugins)
set(C3TO_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/c3to/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(C3TO_NATIVE)
  add_compile_options(-march=native)
endif()
if(C3TO_SANITIZE)
  # -O1 -g1 (after the build type's flags, so they win): line tables for the reports and the
  # usual sanitizer optimisation level, which compile far faster than -O3 with full debug info.
  # -fno-sanitize-recover: a UBSan report aborts the test instead of scrolling past a green one.
  add_compile_options(-fsanitize=${C3TO_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=${C3TO_SANITIZE})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

include(C3toPlugin)
include(C3toFieldConformance)
include(C3toSubdirectories)

add_subdirectory(framework)
add_subdirectory(libs)
add_subdirectory(plugins)
add_subdirectory(apps)

if(C3TO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(C3TO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

# Package config, so that third-party plugins can find_package(c3to).
include(CMakePackageConfigHelpers)
install(DIRECTORY include/c3to DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES cmake/C3toPlugin.cmake cmake/C3toFieldConformance.cmake cmake/c3to_plugin.map DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/c3to)
install(EXPORT c3toTargets NAMESPACE c3to:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/c3to)
configure_package_config_file(cmake/c3toConfig.cmake.in ${CMAKE_BINARY_DIR}/c3toConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/c3to
                              PATH_VARS C3TO_INSTALL_PLUGIN_DIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/c3toConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/c3toConfig.cmake ${CMAKE_BINARY_DIR}/c3toConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/c3to)
