# Each subcommand lives in its own cmd_<name>.cpp; main.cpp lists them.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# outputs.cpp: the output-path checks every writing subcommand shares; plan_setup.cpp: a
# scenario's world file and start state for plan, validate and probe (commands.hpp);
# runtime_files.cpp: where the installed plot scripts are.
add_executable(c3to main.cpp outputs.cpp plan_setup.cpp runtime_files.cpp ${command_sources})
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
# Runtime files: the plot scripts of `c3to fly` and `c3to probe`, installed into
# <prefix>/share/c3to and found there relative to the running binary (runtime_file() in
# commands.hpp), so that an installed c3to needs no source checkout. The build tree gets copies
# at the same place beside its bin/ (re-copied when a script changes), and no source path is
# compiled in.
set(C3TO_RUNTIME_FILES scripts/plot_flight.py scripts/plot_slice.py)
file(RELATIVE_PATH data_dir_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/c3to)
target_compile_definitions(c3to PRIVATE C3TO_DATA_DIR_FROM_BIN="${data_dir_from_bin}")
cmake_path(SET build_data_dir NORMALIZE ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${data_dir_from_bin})
foreach(file IN LISTS C3TO_RUNTIME_FILES)
  get_filename_component(folder ${file} DIRECTORY)
  configure_file(${PROJECT_SOURCE_DIR}/${file} ${build_data_dir}/${file} COPYONLY)
  install(FILES ${PROJECT_SOURCE_DIR}/${file} DESTINATION ${CMAKE_INSTALL_DATADIR}/c3to/${folder})
endforeach()
