c3to_add_test(voxel_esdf_test
  SOURCES tsdf_test.cpp esdf_test.cpp query_test.cpp plugin_test.cpp
  LIBRARIES voxel_esdf_core c3to_framework Threads::Threads)
