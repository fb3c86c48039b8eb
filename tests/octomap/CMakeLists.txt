find_package(octomap REQUIRED)
c3to_add_test(octomap_field_test SOURCES octomap_field_test.cpp geb079_test.cpp inside_distance_test.cpp rolling_box_test.cpp octomap_flight_test.cpp
              coarse_edt_test.cpp free_rays_test.cpp changes_test.cpp
              ${PROJECT_SOURCE_DIR}/plugins/octomap_field/inside_distance.cpp ${PROJECT_SOURCE_DIR}/plugins/octomap_field/octree_level.cpp
              LIBRARIES c3to_framework spdlog::spdlog ${OCTOMAP_LIBRARIES})
target_include_directories(octomap_field_test PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/plugins/octomap_field)
# Not build dependencies of the test binary, but the tests load them (the geb079 flight plans
# with examples/pipelines/octomap_geb079.yaml).
add_dependencies(octomap_field_test c3to_plugin_octomap_field c3to_plugin_ceres_solver c3to_plugin_goal_selectors
                 c3to_plugin_quintic_polynomial c3to_plugin_voxel_esdf_field)
