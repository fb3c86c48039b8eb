# Small libraries shared by the framework and in-tree plugins, outside the public API.

# octree_io: OctoMap files read with checks (the OctoMap library's own readers recurse unchecked
# into truncated files): the framework's OctoMap ground truths and octomap_field.
find_package(octomap REQUIRED)
add_library(c3to_octree_io STATIC octree_io/octree_file.cpp)
set_target_properties(c3to_octree_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(c3to_octree_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(c3to_octree_io PUBLIC c3to_api ${OCTOMAP_LIBRARIES})
