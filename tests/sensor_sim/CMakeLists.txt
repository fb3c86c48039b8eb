c3to_add_test(sensor_sim_test SOURCES sensor_sim_test.cpp LIBRARIES c3to_framework)
find_package(octomap REQUIRED)
c3to_add_test(ground_truth_test SOURCES ground_truth_test.cpp lidar_ground_truth_test.cpp LIBRARIES c3to_framework ${OCTOMAP_LIBRARIES})
target_include_directories(ground_truth_test PRIVATE ${OCTOMAP_INCLUDE_DIRS})
