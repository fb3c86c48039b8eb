add_library(pipeline_test_classes MODULE pipeline_test_classes.cpp)
set_target_properties(pipeline_test_classes PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins/pipeline)
target_link_libraries(pipeline_test_classes PRIVATE c3to_api)

c3to_add_test(pipeline_test SOURCES pipeline_test.cpp LIBRARIES c3to_framework)
add_dependencies(pipeline_test pipeline_test_classes c3to_plugin_analytic_field c3to_plugin_quintic_polynomial)
target_compile_definitions(pipeline_test PRIVATE C3TO_PIPELINE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins/pipeline")

c3to_add_test(params_test SOURCES params_test.cpp LIBRARIES c3to_framework)

c3to_add_test(pipeline_builder_test SOURCES pipeline_builder_test.cpp LIBRARIES c3to_framework)
add_dependencies(pipeline_builder_test c3to_plugin_analytic_field c3to_plugin_quintic_polynomial c3to_plugin_ceres_solver
                 c3to_plugin_goal_selectors)

c3to_add_test(option_table_test SOURCES option_table_test.cpp LIBRARIES c3to_framework)
