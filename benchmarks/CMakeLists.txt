# Every folder here with a CMakeLists.txt is one group of benchmarks.
c3to_add_subdirectories()
