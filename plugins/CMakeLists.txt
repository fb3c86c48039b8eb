# Every folder here with a CMakeLists.txt is one plugin (or a group built from one folder).
c3to_add_subdirectories()
