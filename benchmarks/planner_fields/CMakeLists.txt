# The two-stage planning loop on the S1 scenario over the analytic field, the voxel ESDF built from
# simulated LiDAR scans, and a trained 4 x 256 SIREN through its three evaluators, in one program.
if(NOT TARGET c3to_plugin_siren_field)
  return()
endif()
add_executable(planner_fields_benchmark planner_fields_benchmark.cpp s1_maps.cpp)
target_compile_definitions(planner_fields_benchmark PRIVATE C3TO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                            C3TO_BUILD_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(planner_fields_benchmark PRIVATE c3to_framework benchmark::benchmark)
add_dependencies(planner_fields_benchmark c3to_plugin_ceres_solver c3to_plugin_goal_selectors
                 c3to_plugin_analytic_field c3to_plugin_quintic_polynomial c3to_plugin_siren_field
                 c3to_plugin_voxel_esdf_field)
