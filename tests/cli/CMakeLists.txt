c3to_add_test(cli_test SOURCES cli_test.cpp plan_cli_test.cpp fly_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(cli_test c3to c3to_plugin_analytic_field c3to_plugin_quintic_polynomial c3to_plugin_ceres_solver
                 c3to_plugin_goal_selectors)
target_compile_definitions(cli_test PRIVATE C3TO_EXE="$<TARGET_FILE:c3to>")
