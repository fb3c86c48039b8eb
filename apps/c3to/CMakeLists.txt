# Each subcommand lives in its own cmd_<name>.cpp; main.cpp lists them.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(c3to main.cpp ${command_sources})
target_link_libraries(c3to PRIVATE c3to_framework CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
# `c3to info` reads OctoMap files itself (no plugin needed to inspect one).
find_package(octomap REQUIRED)
target_include_directories(c3to PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(c3to PRIVATE ${OCTOMAP_LIBRARIES})
install(TARGETS c3to RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
