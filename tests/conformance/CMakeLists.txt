# The field conformance suite on every field plugin of the tree, and its test of the test.
c3to_add_field_conformance_test(field_conformance_test
  SOURCES field_conformance_test.cpp broken_field_test.cpp
  ENVIRONMENT "C3TO_PLUGIN_PATH=")
target_include_directories(field_conformance_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(field_conformance_test PRIVATE C3TO_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(field_conformance_test c3to_plugin_analytic_field c3to_plugin_mesh_field c3to_plugin_voxel_esdf_field
                 c3to_plugin_octomap_field)
if(TARGET c3to_plugin_siren_field)
  add_dependencies(field_conformance_test c3to_plugin_siren_field)
  target_compile_definitions(field_conformance_test PRIVATE C3TO_HAVE_SIREN=1)
endif()
