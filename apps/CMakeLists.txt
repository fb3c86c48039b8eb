add_subdirectory(c3to)
