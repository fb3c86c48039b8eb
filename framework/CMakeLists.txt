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

# c3to_framework: the host (plugin loader, pipeline, planner, io, simulation). Knows no plugin.
# Sources: every .cpp below framework/ except api/ and testing/ (each area in its own folder: io/,
# planner/ ...).
file(GLOB_RECURSE framework_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER framework_sources EXCLUDE REGEX "/framework/(api|testing)/")
add_library(c3to_framework SHARED ${framework_sources})
target_include_directories(c3to_framework PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c3to_framework PUBLIC c3to_api PRIVATE yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
# io/: point clouds (bzip2, LZF for PCD binary_compressed) and meshes (Assimp).
find_package(BZip2 REQUIRED)
find_package(assimp REQUIRED)
find_library(C3TO_LZF_LIBRARY lzf REQUIRED)
target_link_libraries(c3to_framework PRIVATE BZip2::BZip2 assimp::assimp ${C3TO_LZF_LIBRARY})
# sim/: ground truths (Embree for rays and closest-point queries on meshes and boxes; OctoMap
# files as ground truth, read by libs/octree_io).
find_package(embree 3 REQUIRED)
target_link_libraries(c3to_framework PRIVATE embree c3to_octree_io)
target_compile_definitions(c3to_framework PRIVATE
  C3TO_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${C3TO_INSTALL_PLUGIN_DIR}")
# Exported as c3to::framework: the code behind the installed host headers (plugin_registry.hpp,
# pipeline.hpp, planner.hpp, scenario.hpp, io.hpp, sensor_sim.hpp, ...), for programs that embed c3to.
set_target_properties(c3to_framework PROPERTIES EXPORT_NAME framework VERSION ${PROJECT_VERSION} SOVERSION 0)
add_library(c3to::framework ALIAS c3to_framework)
install(TARGETS c3to_framework EXPORT c3toTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# c3to_field_conformance: the DistanceField conformance checks (c3to/testing/), for our tests and
# third-party field plugins (c3to_add_field_conformance_test() in C3toFieldConformance.cmake).
add_library(c3to_field_conformance SHARED testing/field_conformance.cpp testing/field_checks.cpp testing/probes.cpp
  testing/standard_world.cpp)
target_link_libraries(c3to_field_conformance PUBLIC c3to_framework Threads::Threads)
set_target_properties(c3to_field_conformance PROPERTIES EXPORT_NAME field_conformance VERSION ${PROJECT_VERSION} SOVERSION 0)
add_library(c3to::field_conformance ALIAS c3to_field_conformance)
install(TARGETS c3to_field_conformance EXPORT c3toTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# bench/: nlohmann_json for results.json; the build's own description for the provenance.
target_link_libraries(c3to_framework PRIVATE nlohmann_json::nlohmann_json)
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
target_sources(c3to_framework PRIVATE ${c3to_revision_file})
add_dependencies(c3to_framework c3to_revision)
target_include_directories(c3to_framework PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
