# The project's scripts that compare or summarise bench outputs, on data the tests write.
add_test(NAME scripts.compare_bench COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_bench_test.py
                                            ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.compare_bench PROPERTIES TIMEOUT 60)
