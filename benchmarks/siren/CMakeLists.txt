if(NOT TARGET c3to_plugin_siren_field)
  return()
endif()
set(siren_bench_defs C3TO_BUILD_DIR="${CMAKE_BINARY_DIR}")

add_executable(siren_query_benchmark siren_query_benchmark.cpp)
target_include_directories(siren_query_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/siren)
target_compile_definitions(siren_query_benchmark PRIVATE ${siren_bench_defs})
target_link_libraries(siren_query_benchmark PRIVATE c3to_framework c3to_siren_core benchmark::benchmark)
add_dependencies(siren_query_benchmark c3to_plugin_siren_field c3to_plugin_analytic_field c3to_plugin_voxel_esdf_field)

add_executable(siren_accuracy_benchmark siren_accuracy_benchmark.cpp)
target_include_directories(siren_accuracy_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/siren
                                                            ${PROJECT_SOURCE_DIR}/benchmarks/voxel_esdf)
target_compile_definitions(siren_accuracy_benchmark PRIVATE ${siren_bench_defs})
target_link_libraries(siren_accuracy_benchmark PRIVATE c3to_framework benchmark::benchmark)
add_dependencies(siren_accuracy_benchmark c3to_plugin_siren_field c3to_plugin_analytic_field c3to_plugin_voxel_esdf_field)

add_executable(siren_online_benchmark siren_online_benchmark.cpp)
target_include_directories(siren_online_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/siren)
target_compile_definitions(siren_online_benchmark PRIVATE ${siren_bench_defs} C3TO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(siren_online_benchmark PRIVATE c3to_framework benchmark::benchmark Threads::Threads)
add_dependencies(siren_online_benchmark c3to_plugin_siren_field c3to_plugin_voxel_esdf_field c3to_plugin_ceres_solver
                 c3to_plugin_goal_selectors c3to_plugin_quintic_polynomial c3to_plugin_analytic_field)
