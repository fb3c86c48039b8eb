add_executable(planner_benchmark planner_benchmark.cpp)
target_link_libraries(planner_benchmark PRIVATE c3to_framework benchmark::benchmark)
target_compile_definitions(planner_benchmark PRIVATE C3TO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(planner_benchmark c3to_plugin_ceres_solver c3to_plugin_goal_selectors c3to_plugin_analytic_field
                 c3to_plugin_quintic_polynomial)
