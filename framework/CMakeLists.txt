# c3to_api: the implementation behind include/c3to/ that plugins link (parameters, worlds, the
# ground-truth interface and its analytic and union kinds).
add_library(c3to_api SHARED
  api/params.cpp
  api/yaml_read.cpp
  api/world.cpp
  api/world_rays.cpp
  api/ground_truth.cpp
  api/distance_field.cpp
  api/trajectory.cpp
  api/goal_selector.cpp
  api/distance_grid.cpp)
target_include_directories(c3to_api PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c3to_api PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
# The public headers use C++17 (std::variant, std::optional, inline variables): a consumer that
# does not ask for C++17 itself still compiles them.
target_compile_features(c3to_api PUBLIC cxx_std_17)
set_target_properties(c3to_api PROPERTIES OUTPUT_NAME c3to_api EXPORT_NAME api VERSION ${PROJECT_VERSION} SOVERSION 0)
add_library(c3to::api ALIAS c3to_api)
install(TARGETS c3to_api EXPORT c3toTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The host: libraries along their jobs, each an explicit source list, linked in one direction
# (OMPL-like layering; -Wl,--no-undefined makes a call against it a link error):
#
#   c3to_api <- c3to_core <- c3to_sim ----+    ground truths from files, sensors (Embree, Assimp, OctoMap)
#                         <- c3to_flight -+    the loop core (what the ROS planner and mapping nodes fly)
#                                         |
#                                         +- c3to_flight_sim    fly(): the loop core with the simulated LiDAR
#                                              <- c3to_bench    c3to bench: modes, results.json, provenance
#
# A host library: shared, public headers in include/c3to/, private ones beside its sources
# (framework/), exported as c3to::<export name>.
function(c3to_add_host_library target export_name)
  add_library(${target} SHARED ${ARGN})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} VERSION ${PROJECT_VERSION} SOVERSION 0)
  add_library(c3to::${export_name} ALIAS ${target})
  install(TARGETS ${target} EXPORT c3toTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# c3to_core: plugin registry and loader, pipeline, planner, scenarios in memory and the world
# generators, the file formats that need no heavy library (point clouds: bzip2, LZF for PCD
# binary_compressed; global paths). Knows no plugin.
c3to_add_host_library(c3to_core core
  plugin_registry.cpp
  elf_check.cpp
  pipeline.cpp
  pipeline_builder.cpp
  planner/arc_length.cpp
  planner/builtin.cpp
  planner/detour.cpp
  planner/plan_call.cpp
  planner/plan_json.cpp
  planner/plan_output.cpp
  planner/plan_report.cpp
  planner/plan_sampling.cpp
  planner/planner.cpp
  planner/planner_options.cpp
  planner/stage_problem.cpp
  planner/stages.cpp
  planner/start_goal.cpp
  planner/time_scale.cpp
  planner/trajectory_metrics.cpp
  planner/validation.cpp
  planner/verdict.cpp
  planner/warm_start.cpp
  planner/terms/dynamic_terms.cpp
  planner/terms/esdf_barrier.cpp
  planner/terms/geometric_terms.cpp
  planner/terms/quadrature.cpp
  scenario/scenario.cpp
  scenario/forest.cpp
  scenario/indoor.cpp
  scenario/indoor_mission.cpp
  io/file_bytes.cpp
  io/path.cpp
  io/pcd.cpp
  io/ply.cpp
  io/xyz.cpp)
find_package(BZip2 REQUIRED)
find_library(C3TO_LZF_LIBRARY lzf REQUIRED)
target_link_libraries(c3to_core PUBLIC c3to_api
  PRIVATE yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} BZip2::BZip2 ${C3TO_LZF_LIBRARY})
target_compile_definitions(c3to_core PRIVATE
  C3TO_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${C3TO_INSTALL_PLUGIN_DIR}")

# c3to_sim: everything that needs Embree, Assimp or OctoMap. Ground truths from files (meshes and
# boxes through Embree for rays and closest points; OctoMap files read by libs/octree_io), meshes
# read through Assimp, the simulated LiDAR and depth camera, and reading scenario files (a
# scenario's ground_truth_file is loaded as it is read).
c3to_add_host_library(c3to_sim sim
  sim/embree_scene.cpp
  sim/ground_truth.cpp
  sim/ground_truth_files.cpp
  sim/scenario_file.cpp
  sim/sensor_sim.cpp
  io/mesh.cpp)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
target_link_libraries(c3to_sim PUBLIC c3to_core PRIVATE yaml-cpp embree assimp::assimp c3to_octree_io)

# c3to_flight: the loop core (LocalLoop, Replanner, GlobalRoute, motions), the Mapper and the
# MappingThread, FlightRecord and a flight's options, result and output files. Nothing here
# senses or reads a ground truth from a file: it is what the ROS planner and mapping nodes fly
# with, without the simulation.
c3to_add_host_library(c3to_flight flight
  flight/flight_options.cpp
  flight/flight_output.cpp
  flight/flight_record.cpp
  flight/flight_result.cpp
  flight/global_route.cpp
  flight/local_loop.cpp
  flight/mapper.cpp
  flight/mapping_thread.cpp
  flight/motion.cpp
  flight/path_progress.cpp
  flight/replanner.cpp)
target_link_libraries(c3to_flight PUBLIC c3to_core PRIVATE nlohmann_json::nlohmann_json Threads::Threads)

# c3to_flight_sim: the closed-loop simulator fly() and the prior-map survey. Both compose the loop
# core with the simulated LiDAR (Lidar::capture on the scenario's truth), so they depend on
# c3to_flight and c3to_sim and neither of those on them: the graph stays acyclic and the loop core
# stays free of Embree, Assimp and OctoMap.
c3to_add_host_library(c3to_flight_sim flight_sim
  flight/flight.cpp
  flight/prior_survey.cpp)
target_link_libraries(c3to_flight_sim PUBLIC c3to_flight c3to_sim PRIVATE Threads::Threads)

# c3to_bench: `c3to bench` (bench files, the plan, fly and accuracy modes, results.json and CSV,
# the provenance with the build's own description). It flies through fly() and scans through
# the simulated sensors.
c3to_add_host_library(c3to_bench bench
  bench/accuracy_mode.cpp
  bench/accuracy_summary.cpp
  bench/bench_file.cpp
  bench/bench_json.cpp
  bench/bench_pipelines.cpp
  bench/bench_read.cpp
  bench/csv_output.cpp
  bench/field_accuracy.cpp
  bench/field_build.cpp
  bench/fly_mode.cpp
  bench/modes.cpp
  bench/ompl_log.cpp
  bench/outputs.cpp
  bench/overrides.cpp
  bench/plan_mode.cpp
  bench/provenance.cpp
  bench/run_bench.cpp
  bench/run_metrics.cpp
  bench/summary.cpp)
target_link_libraries(c3to_bench PUBLIC c3to_flight_sim PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(C3TO_BENCH_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} -Wall -Wextra C3TO_NATIVE=${C3TO_NATIVE} C3TO_SANITIZE=${C3TO_SANITIZE}")
configure_file(bench/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/bench/build_info.hpp @ONLY)
# The revision is taken at each build (the file is rewritten only when it changed, so an unchanged
# tree relinks nothing): a bench records the revision its binary was built from.
set(c3to_revision_file ${CMAKE_CURRENT_BINARY_DIR}/bench/build_revision.cpp)
add_custom_target(c3to_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${c3to_revision_file}
          -P ${PROJECT_SOURCE_DIR}/cmake/C3toRevision.cmake
  BYPRODUCTS ${c3to_revision_file}
  COMMENT "Recording the source revision")
target_sources(c3to_bench PRIVATE ${c3to_revision_file})
add_dependencies(c3to_bench c3to_revision)
target_include_directories(c3to_bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# c3to::framework: all host libraries, for programs that embed c3to whole (the code behind every
# installed host header) and for consumers that named it before the split.
add_library(c3to_framework INTERFACE)
target_link_libraries(c3to_framework INTERFACE c3to_core c3to_sim c3to_flight c3to_flight_sim c3to_bench)
set_target_properties(c3to_framework PROPERTIES EXPORT_NAME framework)
add_library(c3to::framework ALIAS c3to_framework)
install(TARGETS c3to_framework EXPORT c3toTargets)

# c3to_field_conformance: the DistanceField conformance checks (c3to/testing/), for our tests and
# third-party field plugins (c3to_add_field_conformance_test() in C3toFieldConformance.cmake).
add_library(c3to_field_conformance SHARED testing/field_conformance.cpp testing/field_checks.cpp testing/probes.cpp
  testing/standard_world.cpp)
target_link_libraries(c3to_field_conformance PUBLIC c3to_framework Threads::Threads)
set_target_properties(c3to_field_conformance PROPERTIES EXPORT_NAME field_conformance VERSION ${PROJECT_VERSION} SOVERSION 0)
add_library(c3to::field_conformance ALIAS c3to_field_conformance)
install(TARGETS c3to_field_conformance EXPORT c3toTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

