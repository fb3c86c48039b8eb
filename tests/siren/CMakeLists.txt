if(NOT TARGET c3to_plugin_siren_field)
  return()
endif()
c3to_add_test(siren_field_test
  SOURCES siren_evaluation_test.cpp siren_model_file_test.cpp siren_training_test.cpp siren_changes_test.cpp
  LIBRARIES c3to_framework Threads::Threads)
add_dependencies(siren_field_test c3to_plugin_siren_field c3to_plugin_analytic_field c3to_plugin_voxel_esdf_field)

# The trainers' numerics, directly on the plugin's core.
c3to_add_test(siren_trainer_test
  SOURCES siren_trainer_test.cpp siren_parts_test.cpp siren_box_growth_test.cpp siren_bf16_test.cpp
  LIBRARIES c3to_siren_core c3to_framework Threads::Threads)

# `c3to map --teacher` end to end.
c3to_add_test(siren_map_cli_test SOURCES siren_map_cli_test.cpp LIBRARIES c3to_framework)
add_dependencies(siren_map_cli_test c3to c3to_plugin_siren_field c3to_plugin_voxel_esdf_field)
target_compile_definitions(siren_map_cli_test PRIVATE C3TO_EXE="$<TARGET_FILE:c3to>")

# The paper's design flown closed-loop (lock-step and real time).
c3to_add_test(siren_flight_test SOURCES siren_flight_test.cpp LIBRARIES c3to_framework)
add_dependencies(siren_flight_test c3to_plugin_siren_field c3to_plugin_voxel_esdf_field c3to_plugin_ceres_solver
                 c3to_plugin_goal_selectors c3to_plugin_quintic_polynomial)
