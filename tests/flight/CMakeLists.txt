c3to_add_test(flight_test SOURCES flight_test.cpp motion_test.cpp continuity_test.cpp path_progress_test.cpp flight_options_test.cpp
              realtime_test.cpp global_route_test.cpp open_poles_test.cpp
              local_loop_test.cpp
              LIBRARIES c3to_framework)
target_include_directories(flight_test PRIVATE ${PROJECT_SOURCE_DIR}/framework ${PROJECT_SOURCE_DIR}/tests/planner)
add_dependencies(flight_test c3to_framework c3to_plugin_ceres_solver c3to_plugin_goal_selectors c3to_plugin_analytic_field
                 c3to_plugin_quintic_polynomial c3to_plugin_voxel_esdf_field c3to_plugin_global_planners
                 c3to_plugin_mesh_field c3to_plugin_octomap_field)
# The mapping thread alone: it needs no plugin, so a ThreadSanitizer build of it is quick.
c3to_add_test(mapping_thread_test SOURCES mapping_thread_test.cpp LIBRARIES c3to_framework)

# `c3to fly` draws its five plots (scripts/plot_flight.py with Debian's matplotlib, which
# scripts/install-deps.sh installs; the test fails without it).
add_test(NAME flight.plots_are_drawn
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/flight_plots_test.py $<TARGET_FILE:c3to> ${PROJECT_SOURCE_DIR})
set_tests_properties(flight.plots_are_drawn PROPERTIES ENVIRONMENT "C3TO_PLUGIN_PATH=" TIMEOUT 300)
