# Each subcommand lives in its own cmd_<name>.cpp; main.cpp lists them.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(c3to main.cpp ${command_sources})
target_link_libraries(c3to PRIVATE c3to_framework CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
# `c3to info` reads OctoMap files itself (no plugin needed to inspect one).
find_package(octomap REQUIRED)
target_include_directories(c3to PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(c3to PRIVATE ${OCTOMAP_LIBRARIES})
install(TARGETS c3to EXPORT c3toTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `c3to plan` without --pipeline/--scenario plans the example S1 scenario with the example Ceres
# pipeline, compiled into the binary (re-generated when either file changes).
set(EMBEDDED_PIPELINE_FILE ${PROJECT_SOURCE_DIR}/examples/pipelines/ceres.yaml)
set(EMBEDDED_SCENARIO_FILE ${PROJECT_SOURCE_DIR}/examples/scenarios/s1_corridor_one_obstacle.yaml)
file(READ ${EMBEDDED_PIPELINE_FILE} EMBEDDED_PIPELINE)
file(READ ${EMBEDDED_SCENARIO_FILE} EMBEDDED_SCENARIO)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${EMBEDDED_PIPELINE_FILE} ${EMBEDDED_SCENARIO_FILE})
configure_file(embedded_examples.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp @ONLY)
target_sources(c3to PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp)
target_include_directories(c3to PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
