# An out-of-tree c3to plugin, built against an installed c3to:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<c3to prefix> && cmake --build build
#   <c3to prefix>/bin/c3to --plugin-path build plugins
#   ctest --test-dir build      # the DistanceField conformance tests (needs GoogleTest)
cmake_minimum_required(VERSION 3.20)
project(c3to_wall_field CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(c3to 0.1 REQUIRED)
c3to_add_plugin(wall_field SOURCES wall_field.cpp)

find_package(GTest)
if(GTest_FOUND)
  enable_testing()
  c3to_add_field_conformance_test(wall_field_conformance_test SOURCES wall_field_conformance_test.cpp)
  target_compile_definitions(wall_field_conformance_test PRIVATE
                             WALL_FIELD_PLUGIN="$<TARGET_FILE:c3to_plugin_wall_field>")
  add_dependencies(wall_field_conformance_test c3to_plugin_wall_field)
endif()
