# A program that embeds c3to through the installed package: the host library c3to::framework
# provides the code of the installed io.hpp and sensor_sim.hpp.
cmake_minimum_required(VERSION 3.20)
project(c3to_embedding CXX)
find_package(c3to 0.1 REQUIRED)
add_executable(scan_to_ply main.cpp)
target_link_libraries(scan_to_ply PRIVATE c3to::framework)
