c3to_add_test(test_nlopt_solver SOURCES test_nlopt_solver.cpp LIBRARIES c3to_framework)
# The tests load the plugin from the build tree, so it must be built first.
add_dependencies(test_nlopt_solver c3to_plugin_nlopt_solver)
