# c3to_add_field_conformance_test(<name> SOURCES <files...> [LIBRARIES <targets...>]
#                                 [ENVIRONMENT <VAR=value>...])
#
# Builds the GoogleTest program <name> from SOURCES, which define a factory for the field plugin
# under test and expand C3TO_FIELD_CONFORMANCE_TESTS (c3to/testing/field_conformance_gtest.hpp),
# links it with the conformance checks (c3to::field_conformance from an installed package,
# c3to_field_conformance inside the c3to tree) and GoogleTest, and registers its tests with ctest.
function(c3to_add_field_conformance_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;ENVIRONMENT" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "c3to_add_field_conformance_test(${name}): SOURCES is required")
  endif()
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
  add_executable(${name} ${ARG_SOURCES})
  if(TARGET c3to_field_conformance)
    target_link_libraries(${name} PRIVATE c3to_field_conformance)
  else()
    target_link_libraries(${name} PRIVATE c3to::field_conformance)
  endif()
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}" TIMEOUT 300)
endfunction()
