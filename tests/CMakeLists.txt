include(GoogleTest)

# c3to_add_test(<name> SOURCES <files...> [LIBRARIES <targets...>])
# One GoogleTest executable; its tests are registered with ctest individually.
function(c3to_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE C3TO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             C3TO_BUILD_DIR="${CMAKE_BINARY_DIR}"
                                             C3TO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "C3TO_PLUGIN_PATH=" TIMEOUT 600)
endfunction()

c3to_add_subdirectories()
