# A program that embeds c3to through the installed package, linking only the host library it uses:
# c3to::sim provides the code of the installed sensor_sim.hpp and, through c3to::core, of io.hpp.
cmake_minimum_required(VERSION 3.20)
project(c3to_embedding CXX)
find_package(c3to 0.1 REQUIRED)
add_executable(scan_to_ply main.cpp)
target_link_libraries(scan_to_ply PRIVATE c3to::sim)
