add_executable(sim_benchmarks sim_benchmarks.cpp)
target_link_libraries(sim_benchmarks PRIVATE c3to_framework benchmark::benchmark)
target_include_directories(sim_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
