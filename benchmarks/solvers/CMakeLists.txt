add_executable(bench_nlopt_solver bench_nlopt_solver.cpp)
target_link_libraries(bench_nlopt_solver PRIVATE c3to_framework benchmark::benchmark)
# The planner-shaped synthetic problem is shared with the solver tests.
target_include_directories(bench_nlopt_solver PRIVATE ${PROJECT_SOURCE_DIR}/tests/nlopt)
target_compile_definitions(bench_nlopt_solver PRIVATE C3TO_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(bench_nlopt_solver c3to_plugin_nlopt_solver)
