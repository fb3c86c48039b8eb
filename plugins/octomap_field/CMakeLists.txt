find_package(octomap REQUIRED)
find_package(dynamicEDT3D REQUIRED)
c3to_add_plugin(octomap_field
  SOURCES octomap_field.cpp octomap_options.cpp free_rays.cpp edt_grid.cpp edt_plan.cpp inside_distance.cpp octree_inspector.cpp octree_level.cpp
          change_log.cpp octree_changes.cpp
  LIBRARIES c3to_octree_io spdlog::spdlog ${OCTOMAP_LIBRARIES} ${DYNAMICEDT3D_LIBRARIES}
  INCLUDE_DIRS ${OCTOMAP_INCLUDE_DIRS} ${DYNAMICEDT3D_INCLUDE_DIRS})
