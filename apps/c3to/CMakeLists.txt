# Each subcommand lives in its own cmd_<name>.cpp; main.cpp lists them.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# outputs.cpp: the output-path checks every writing subcommand shares; plan_setup.cpp: a
# scenario's world file and start state for plan, validate and probe (commands.hpp).
add_executable(c3to main.cpp outputs.cpp plan_setup.cpp ${command_sources})
target_link_libraries(c3to PRIVATE c3to_framework c3to_octree_io CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
install(TARGETS c3to EXPORT c3toTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `c3to plan` without --pipeline/--scenario plans the example S1 scenario with the example Ceres
# pipeline, compiled into the binary (re-generated when either file changes).
set(EMBEDDED_PIPELINE_FILE ${PROJECT_SOURCE_DIR}/examples/pipelines/ceres.yaml)
set(EMBEDDED_SCENARIO_FILE ${PROJECT_SOURCE_DIR}/examples/scenarios/s1_corridor_one_obstacle.yaml)
file(READ ${EMBEDDED_PIPELINE_FILE} EMBEDDED_PIPELINE)
file(READ ${EMBEDDED_SCENARIO_FILE} EMBEDDED_SCENARIO)
# `c3to fly` without --pipeline flies the paper's design, a SIREN taught by a voxel ESDF (see
# docs/flight.md).
set(EMBEDDED_FLIGHT_PIPELINE_FILE ${PROJECT_SOURCE_DIR}/examples/pipelines/flight_siren_voxel.yaml)
file(READ ${EMBEDDED_FLIGHT_PIPELINE_FILE} EMBEDDED_FLIGHT_PIPELINE)
get_filename_component(EMBEDDED_FLIGHT_PIPELINE_NAME ${EMBEDDED_FLIGHT_PIPELINE_FILE} NAME)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${EMBEDDED_PIPELINE_FILE} ${EMBEDDED_SCENARIO_FILE}
             ${EMBEDDED_FLIGHT_PIPELINE_FILE})
configure_file(embedded_examples.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp @ONLY)
target_sources(c3to PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp)
target_include_directories(c3to PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# `c3to bench` writes its plotting script (matplotlib) into the output directory and runs it.
set(BENCH_PLOTS_FILE ${CMAKE_CURRENT_SOURCE_DIR}/bench_plots.py)
file(READ ${BENCH_PLOTS_FILE} BENCH_PLOTS_SCRIPT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BENCH_PLOTS_FILE})
configure_file(bench_plots.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/bench_plots.cpp @ONLY)
target_sources(c3to PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/bench_plots.cpp)
# `c3to fly` runs scripts/plot_flight.py from the source tree for its plots.
target_compile_definitions(c3to PRIVATE C3TO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
