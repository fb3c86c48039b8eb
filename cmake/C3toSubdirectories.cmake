# c3to_add_subdirectories(): adds every sub-folder of the current source folder that holds a
# CMakeLists.txt, in name order (plugins, tests and benchmarks are one folder per area).
function(c3to_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(dir ${children})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
