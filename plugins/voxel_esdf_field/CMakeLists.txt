# The map core is a static library so that tests and the benchmark can drive it directly.
add_library(voxel_esdf_core STATIC
  config.cpp voxel_grid.cpp frame_normals.cpp tsdf_integrator.cpp esdf_updater.cpp snapshot.cpp map_file.cpp voxel_esdf_map.cpp
  map_changes.cpp)
target_link_libraries(voxel_esdf_core PUBLIC c3to_api)
target_include_directories(voxel_esdf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(voxel_esdf_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

c3to_add_plugin(voxel_esdf_field SOURCES voxel_esdf_field.cpp map_file_inspector.cpp LIBRARIES voxel_esdf_core)
