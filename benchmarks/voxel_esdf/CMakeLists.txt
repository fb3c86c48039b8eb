# The Voxblox simulation_eval protocol on the voxel ESDF core (see docs/voxel_esdf.md).
add_executable(voxel_simulation_eval simulation_eval.cpp)
target_link_libraries(voxel_simulation_eval PRIVATE voxel_esdf_core c3to_framework CLI11::CLI11)
