# An out-of-tree c3to plugin, built against an installed c3to:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<c3to prefix> && cmake --build build
#   <c3to prefix>/bin/c3to --plugin-path build plugins
cmake_minimum_required(VERSION 3.20)
project(c3to_wall_field CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(c3to 0.1 REQUIRED)
c3to_add_plugin(wall_field SOURCES wall_field.cpp)
