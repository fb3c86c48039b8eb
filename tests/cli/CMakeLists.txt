c3to_add_test(cli_test SOURCES cli_test.cpp)
add_dependencies(cli_test c3to c3to_plugin_analytic_field c3to_plugin_quintic_polynomial)
target_compile_definitions(cli_test PRIVATE C3TO_EXE="$<TARGET_FILE:c3to>")
