# Installs c3to into a scratch prefix, builds examples/third_party_plugin against the installed
# package with find_package(c3to), and loads the result with the installed c3to.
add_test(NAME install.third_party_plugin_builds_and_loads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/third_party_plugin.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/examples/third_party_plugin ${CMAKE_GENERATOR} ${PROJECT_SOURCE_DIR}
                 "${C3TO_SANITIZE}")
set_tests_properties(install.third_party_plugin_builds_and_loads PROPERTIES TIMEOUT 600 RUN_SERIAL ON)

# An installed c3to needs no source checkout: it flies and plots from its prefix alone
# (runtime_file(), apps/c3to/commands.hpp).
add_test(NAME install.runtime_files_found_without_source
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runtime_files.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.runtime_files_found_without_source PROPERTIES TIMEOUT 900)
