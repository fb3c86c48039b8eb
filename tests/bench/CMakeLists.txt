c3to_add_test(bench_cli_test SOURCES bench_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_include_directories(bench_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(bench_cli_test c3to c3to_plugin_analytic_field c3to_plugin_quintic_polynomial c3to_plugin_ceres_solver
                 c3to_plugin_goal_selectors c3to_plugin_global_planners c3to_plugin_voxel_esdf_field)
target_compile_definitions(bench_cli_test PRIVATE C3TO_EXE="$<TARGET_FILE:c3to>")

# A real single-node Slurm cluster runs the tiny bench as a 4-task array (needs slurm-wlm and
# munge, installed by scripts/install-deps.sh; the daemons run as the current user).
add_test(NAME BenchSlurm.ArrayOfFourSlicesMergesToTheUnshardedRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:c3to> ${PROJECT_SOURCE_DIR})
set_tests_properties(BenchSlurm.ArrayOfFourSlicesMergesToTheUnshardedRun PROPERTIES
                     ENVIRONMENT "C3TO_PLUGIN_PATH=" TIMEOUT 600)
