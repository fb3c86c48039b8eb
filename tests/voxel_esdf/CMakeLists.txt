c3to_add_test(voxel_esdf_test
  SOURCES tsdf_test.cpp esdf_test.cpp query_test.cpp plugin_test.cpp free_rays_test.cpp changes_test.cpp
  LIBRARIES voxel_esdf_core c3to_framework Threads::Threads)
# The change tests apply another class's changes and ask a static field for its own.
add_dependencies(voxel_esdf_test c3to_plugin_voxel_esdf_field c3to_plugin_octomap_field c3to_plugin_analytic_field)

# The accuracy benchmark's protocol (needs the benchmark program).
if(C3TO_BUILD_BENCHMARKS)  # the program is defined in benchmarks/, after tests/
  c3to_add_test(voxel_simulation_eval_test SOURCES simulation_eval_test.cpp)
  add_dependencies(voxel_simulation_eval_test voxel_simulation_eval)
  target_compile_definitions(voxel_simulation_eval_test PRIVATE VOXEL_SIMULATION_EVAL_EXE="$<TARGET_FILE:voxel_simulation_eval>")
endif()
