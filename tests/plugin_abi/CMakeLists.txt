# Plugins for the loader tests, built into <build>/test_plugins (outside the default search path).
set(test_plugin_dir ${CMAKE_BINARY_DIR}/test_plugins)
function(test_plugin name source)
  add_library(${name} MODULE plugins/${source})
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir})
  target_link_libraries(${name} PRIVATE c3to_api)
endfunction()
test_plugin(good_plugin good_plugin.cpp)
test_plugin(duplicate_class duplicate_class.cpp)
test_plugin(no_descriptor no_descriptor.cpp)
test_plugin(wrong_abi wrong_abi.cpp)
test_plugin(wrong_build_tag wrong_build_tag.cpp)
# Left with an undefined symbol on purpose: dlopen(RTLD_NOW) must refuse it.
test_plugin(missing_symbol missing_symbol.cpp)

c3to_add_test(plugin_abi_test SOURCES loader_test.cpp LIBRARIES c3to_framework spdlog::spdlog)
add_dependencies(plugin_abi_test good_plugin duplicate_class no_descriptor wrong_abi wrong_build_tag missing_symbol
                 c3to_plugin_analytic_field c3to_plugin_quintic_polynomial)
target_compile_definitions(plugin_abi_test PRIVATE C3TO_TEST_PLUGIN_DIR="${test_plugin_dir}")

# Every plugin of the build tree exports exactly one dynamic symbol, its entry point.
add_test(NAME plugin_abi.plugins_export_only_their_entry_point
         COMMAND bash -c "set -e; n=0; for f in '${C3TO_PLUGIN_OUTPUT_DIR}'/*.so; do n=$((n+1)); s=$(nm -D --defined-only \"$f\" | awk '{print $3}'); [ \"$s\" = c3to_plugin_descriptor ] || { echo \"$f exports: $s\"; exit 1; }; done; [ $n -gt 0 ]")
