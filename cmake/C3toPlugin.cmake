# c3to_add_plugin(<name> SOURCES <files...> [LIBRARIES <targets...>] [INCLUDE_DIRS <dirs...>])
#
# Builds the plugin shared object `c3to_<name>.so` against the public API (target c3to::api
# from an installed package, c3to_api inside the c3to tree). Inside the c3to tree it lands in
# <build>/lib/c3to/plugins, where the host finds it; it installs to the plugin directory of the
# c3to it was built against (C3TO_INSTALL_PLUGIN_DIR), where that c3to searches.
#
# After linking, the c3to tool loads the plugin, checks it and writes its manifest
# `c3to_<name>.manifest` (its classes' names and kinds) next to it; the manifest is installed
# with it. The host reads manifests to load only the plugins a pipeline names.
# The plugin exports only its entry point, c3to_plugin_descriptor (a linker version script).
set(_C3TO_PLUGIN_VERSION_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/c3to_plugin.map)

function(c3to_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;INCLUDE_DIRS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "c3to_add_plugin(${name}): SOURCES is required")
  endif()
  set(target c3to_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME c3to_${name}
                                             CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(TARGET c3to_api)
    target_link_libraries(${target} PRIVATE c3to_api)
  else()
    target_link_libraries(${target} PRIVATE c3to::api)
  endif()
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES})
  target_include_directories(${target} PRIVATE ${ARG_INCLUDE_DIRS})
  # Undefined symbols are an error at link time, not a surprise at dlopen time.
  target_link_options(${target} PRIVATE -Wl,--no-undefined)
  # Only the entry point is exported: template and inline code from the headers the plugin uses
  # (Eigen, the standard library, libraries it links statically) stays private to it.
  target_link_options(${target} PRIVATE "-Wl,--version-script=${_C3TO_PLUGIN_VERSION_SCRIPT}")
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${_C3TO_PLUGIN_VERSION_SCRIPT})
  if(TARGET c3to_api)
    set(tool c3to)  # inside the c3to tree (the app is defined later; generator expressions resolve it)
  else()
    set(tool c3to::c3to)
  endif()
  add_custom_command(TARGET ${target} POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E env C3TO_PLUGIN_PATH= ASAN_OPTIONS=detect_leaks=0
                             $<TARGET_FILE:${tool}> plugins --write-manifest $<TARGET_FILE:${target}>
                     COMMENT "Checking c3to_${name} and writing its manifest" VERBATIM)
  add_dependencies(${target} ${tool})
  set_property(GLOBAL APPEND PROPERTY C3TO_PLUGIN_TARGETS ${target})
  if(DEFINED C3TO_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${C3TO_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED C3TO_INSTALL_PLUGIN_DIR)
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION ${C3TO_INSTALL_PLUGIN_DIR})
    install(FILES $<TARGET_FILE_DIR:${target}>/c3to_${name}.manifest DESTINATION ${C3TO_INSTALL_PLUGIN_DIR})
  endif()
endfunction()
