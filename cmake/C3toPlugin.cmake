# c3to_add_plugin(<name> SOURCES <files...> [LIBRARIES <targets...>] [INCLUDE_DIRS <dirs...>])
#
# Builds the plugin shared object `c3to_<name>.so` against the public API (target c3to::api
# from an installed package, c3to_api inside the c3to tree). Inside the c3to tree it lands in
# <build>/lib/c3to/plugins, where the host finds it; it installs to <libdir>/c3to/plugins.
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
  if(DEFINED C3TO_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${C3TO_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED C3TO_INSTALL_PLUGIN_DIR)
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION ${C3TO_INSTALL_PLUGIN_DIR})
  endif()
endfunction()
