# The field conformance suite on every field plugin of the tree, and its test of the test.
c3to_add_field_conformance_test(field_conformance_test
  SOURCES field_conformance_test.cpp broken_field_test.cpp field_safety_test.cpp
  ENVIRONMENT "C3TO_PLUGIN_PATH=")
find_package(octomap REQUIRED)
target_include_directories(field_conformance_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(field_conformance_test PRIVATE ${OCTOMAP_LIBRARIES})
target_compile_definitions(field_conformance_test PRIVATE C3TO_BUILD_DIR="${CMAKE_BINARY_DIR}"
                                                          C3TO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The planning regression tests (field_safety_test.cpp) plan with the Ceres example pipeline.
add_dependencies(field_conformance_test c3to_plugin_analytic_field c3to_plugin_mesh_field c3to_plugin_voxel_esdf_field
                 c3to_plugin_octomap_field c3to_plugin_ceres_solver c3to_plugin_goal_selectors
                 c3to_plugin_quintic_polynomial)
if(TARGET c3to_plugin_siren_field)
  add_dependencies(field_conformance_test c3to_plugin_siren_field)
  target_compile_definitions(field_conformance_test PRIVATE C3TO_HAVE_SIREN=1)
endif()
