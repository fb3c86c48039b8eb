c3to_add_test(cli_test SOURCES cli_test.cpp plan_cli_test.cpp fly_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(cli_test c3to c3to_plugin_analytic_field c3to_plugin_quintic_polynomial c3to_plugin_ceres_solver
                 c3to_plugin_goal_selectors c3to_plugin_global_planners)
target_compile_definitions(cli_test PRIVATE C3TO_EXE="$<TARGET_FILE:c3to>")

# docs/pipeline_reference.md is `c3to plugins --markdown` over every plugin c3to ships (siren_field
# included, so the check runs in builds with the neural field).
if(C3TO_WITH_TORCH)
  get_property(all_plugins GLOBAL PROPERTY C3TO_PLUGIN_TARGETS)
  add_dependencies(cli_test ${all_plugins})
  add_test(NAME cli.pipeline_reference_is_current
           COMMAND bash -c "diff -u '${PROJECT_SOURCE_DIR}/docs/pipeline_reference.md' <(C3TO_PLUGIN_PATH= '$<TARGET_FILE:c3to>' plugins --markdown) || { echo 'docs/pipeline_reference.md is stale: regenerate it with build/bin/c3to plugins --markdown > docs/pipeline_reference.md'; exit 1; }")
endif()

# `c3to info` / `probe` / `scan` / `map` on the field plugins' own formats.
c3to_add_test(map_tools_cli_test SOURCES map_tools_cli_test.cpp LIBRARIES c3to_framework)
add_dependencies(map_tools_cli_test c3to c3to_plugin_octomap_field c3to_plugin_voxel_esdf_field c3to_plugin_analytic_field
                 c3to_plugin_quintic_polynomial c3to_plugin_ceres_solver c3to_plugin_goal_selectors)
target_compile_definitions(map_tools_cli_test PRIVATE C3TO_EXE="$<TARGET_FILE:c3to>")
if(TARGET c3to_plugin_siren_field)
  add_dependencies(map_tools_cli_test c3to_plugin_siren_field)
  target_compile_definitions(map_tools_cli_test PRIVATE C3TO_TEST_SIREN)
endif()

# `c3to probe`: coordinate checks, a field alone, the default slice's frame.
c3to_add_test(probe_cli_test SOURCES probe_cli_test.cpp)
add_dependencies(probe_cli_test c3to c3to_plugin_analytic_field c3to_plugin_quintic_polynomial c3to_plugin_ceres_solver
                 c3to_plugin_goal_selectors)
target_compile_definitions(probe_cli_test PRIVATE C3TO_EXE="$<TARGET_FILE:c3to>")

# Hostile and malformed input (YAML alias bombs and deep nesting, out-of-range options, system
# folders and files as --out, duplicate stages ...) is exit 2 with a message naming the file or
# option, never a hang, a crash or a silent success. Runs in about a second.
add_test(NAME cli.hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.sh $<TARGET_FILE:c3to>
                                         ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.hostile_inputs PROPERTIES ENVIRONMENT "C3TO_PLUGIN_PATH=" TIMEOUT 300)
