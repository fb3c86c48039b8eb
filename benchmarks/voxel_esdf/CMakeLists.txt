# The Voxblox simulation_eval protocol on the voxel ESDF core (see docs/voxel_esdf.md).
add_executable(voxel_simulation_eval simulation_eval.cpp)
target_link_libraries(voxel_simulation_eval PRIVATE voxel_esdf_core c3to_framework CLI11::CLI11)

# Google Benchmark: batched queries and snapshot publishing.
add_executable(voxel_query_bench query_bench.cpp)
target_link_libraries(voxel_query_bench PRIVATE voxel_esdf_core c3to_framework benchmark::benchmark)
