# An out-of-tree c3to plugin, built against an installed c3to:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<c3to prefix> && cmake --build build
#   <c3to prefix>/bin/c3to --plugin-path build plugins      # use it from the build tree, or
#   cmake --install build                                   # install it where that c3to searches
#   ctest --test-dir build      # the DistanceField conformance tests (needs GoogleTest)
# c3to::api carries the C++17 requirement; c3to_add_plugin() exports only the entry point and
# writes the plugin's manifest.
cmake_minimum_required(VERSION 3.20)
project(c3to_wall_field CXX)
find_package(c3to 0.1 REQUIRED)
c3to_add_plugin(wall_field SOURCES wall_field.cpp next_waypoint.cpp altitude_hold.cpp)

find_package(GTest)
if(GTest_FOUND)
  enable_testing()
  c3to_add_field_conformance_test(wall_field_conformance_test SOURCES wall_field_conformance_test.cpp)
  target_compile_definitions(wall_field_conformance_test PRIVATE
                             WALL_FIELD_PLUGIN="$<TARGET_FILE:c3to_plugin_wall_field>")
  add_dependencies(wall_field_conformance_test c3to_plugin_wall_field)
endif()
