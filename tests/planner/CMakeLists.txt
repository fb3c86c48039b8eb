set(planner_deps c3to_framework c3to_plugin_ceres_solver c3to_plugin_goal_selectors c3to_plugin_analytic_field
    c3to_plugin_quintic_polynomial)

c3to_add_test(planner_test SOURCES planner_test.cpp LIBRARIES c3to_framework)
add_dependencies(planner_test ${planner_deps})

c3to_add_test(cost_terms_test SOURCES cost_terms_test.cpp LIBRARIES c3to_framework)
add_dependencies(cost_terms_test ${planner_deps})

foreach(name stage_problem_test goal_selector_test scenario_test planner_safety_test)
  c3to_add_test(${name} SOURCES ${name}.cpp LIBRARIES c3to_framework)
  add_dependencies(${name} ${planner_deps})
endforeach()
# The stage problem is the framework's own (framework/planner/stage_problem.hpp, term_support.hpp).
foreach(name cost_terms_test stage_problem_test goal_selector_test)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/framework)
endforeach()

# Enabled once the nlopt solver plugin is in the tree.
if(EXISTS ${PROJECT_SOURCE_DIR}/plugins/nlopt_solver)
  c3to_add_test(nlopt_planning_test SOURCES nlopt_planning_test.cpp LIBRARIES c3to_framework nlohmann_json::nlohmann_json)
  add_dependencies(nlopt_planning_test c3to c3to_plugin_nlopt_solver ${planner_deps})
  # Poles in the open and a sparse path with the Ceres and NLopt L-BFGS example pipelines.
  c3to_add_test(open_field_test SOURCES open_field_test.cpp LIBRARIES c3to_framework)
  add_dependencies(open_field_test c3to_plugin_nlopt_solver ${planner_deps})
endif()

# The generated indoor floor needs the framework alone.
c3to_add_test(indoor_scenario_test SOURCES indoor_scenario_test.cpp LIBRARIES c3to_framework)

# The planner's units on their own (framework/planner/: start check and goal selection, time
# scale, detours, validation and verdict) on small analytic inputs, and a plan result's sampling.
c3to_add_test(planner_units_test SOURCES start_goal_test.cpp time_scale_test.cpp detour_test.cpp validation_test.cpp
              plan_sampling_test.cpp LIBRARIES c3to_framework Threads::Threads)
target_include_directories(planner_units_test PRIVATE ${PROJECT_SOURCE_DIR}/framework)
add_dependencies(planner_units_test ${planner_deps})
