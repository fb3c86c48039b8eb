c3to_add_test(io_test SOURCES point_cloud_test.cpp path_test.cpp mesh_io_test.cpp LIBRARIES c3to_framework)
