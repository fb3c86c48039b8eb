c3to_add_test(bench_cli_test SOURCES bench_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_include_directories(bench_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(bench_cli_test c3to c3to_plugin_analytic_field c3to_plugin_quintic_polynomial c3to_plugin_ceres_solver
                 c3to_plugin_goal_selectors)
target_compile_definitions(bench_cli_test PRIVATE C3TO_EXE="$<TARGET_FILE:c3to>")
