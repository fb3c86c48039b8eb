find_package(assimp REQUIRED)
c3to_add_plugin(mesh_field SOURCES mesh_field.cpp triangle_bvh.cpp mesh_load.cpp LIBRARIES assimp::assimp)
