# The ROS 1 (Noetic) nodes and the rosbag replay, as Debian ships ROS: pkg-config files for the
# libraries and plain headers for the messages. (Debian's catkin CMake configs pull in catkin and
# ament at configure time, so they are not used.) Nothing else in c3to includes a ROS header.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(C3TO_ROSCPP QUIET IMPORTED_TARGET roscpp)
endif()
# rosbag_storage's .pc requires pluginlib's, which Debian does not ship: find it by hand.
find_library(C3TO_ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_library(C3TO_CONSOLE_BRIDGE_LIBRARY console_bridge)
find_library(C3TO_ROSLZ4_LIBRARY roslz4)
find_path(C3TO_ROSBAG_INCLUDE_DIR rosbag/bag.h)
# rosbag/bag.h includes pluginlib, whose Debian headers (shared with ROS 2) live one folder down.
set(C3TO_ROSBAG_INCLUDE_DIRS)
foreach(header pluginlib/class_loader.hpp class_loader/class_loader.hpp ament_index_cpp/get_resource.hpp
               rcpputils/filesystem_helper.hpp rcutils/logging_macros.h)
  string(REGEX REPLACE "/.*" "" package ${header})
  find_path(C3TO_${package}_INCLUDE_DIR ${header} PATH_SUFFIXES ${package})
  list(APPEND C3TO_ROSBAG_INCLUDE_DIRS ${C3TO_${package}_INCLUDE_DIR})
endforeach()
find_path(C3TO_ROS_MSGS_INCLUDE_DIR sensor_msgs/PointCloud2.h)
foreach(header nav_msgs/Odometry.h nav_msgs/Path.h geometry_msgs/AccelStamped.h trajectory_msgs/MultiDOFJointTrajectory.h
               visualization_msgs/MarkerArray.h diagnostic_msgs/DiagnosticArray.h std_msgs/UInt8MultiArray.h
               std_msgs/Empty.h)
  if(C3TO_ROS_MSGS_INCLUDE_DIR AND NOT EXISTS ${C3TO_ROS_MSGS_INCLUDE_DIR}/${header})
    set(C3TO_ROS_MSGS_INCLUDE_DIR C3TO_ROS_MSGS_INCLUDE_DIR-NOTFOUND)
  endif()
endforeach()
if(NOT C3TO_ROSCPP_FOUND OR NOT C3TO_ROSBAG_STORAGE_LIBRARY OR NOT C3TO_ROSBAG_INCLUDE_DIR OR NOT C3TO_pluginlib_INCLUDE_DIR
   OR NOT C3TO_class_loader_INCLUDE_DIR OR NOT C3TO_ament_index_cpp_INCLUDE_DIR OR NOT C3TO_rcpputils_INCLUDE_DIR
   OR NOT C3TO_rcutils_INCLUDE_DIR
   OR NOT C3TO_ROS_MSGS_INCLUDE_DIR)
  message(STATUS "ROS 1 not found (roscpp, rosbag_storage, the message headers; scripts/install-deps.sh installs them): "
                 "no ROS nodes, no c3to replay")
  set(C3TO_ROS_FOUND OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "ROS 1 found: building the ROS nodes and c3to_replay")
set(C3TO_ROS_FOUND ON PARENT_SCOPE)

# Few translation units include ROS headers (they are heavy): the shared conversions once, then
# one file per program.
add_library(c3to_ros STATIC ros_convert.cpp field_change_applier.cpp)
target_include_directories(c3to_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${C3TO_ROSBAG_INCLUDE_DIR} ${C3TO_ROSBAG_INCLUDE_DIRS})
target_link_libraries(c3to_ros PUBLIC c3to_core c3to_flight PkgConfig::C3TO_ROSCPP nlohmann_json::nlohmann_json
                      ${C3TO_ROSBAG_STORAGE_LIBRARY} ${C3TO_CONSOLE_BRIDGE_LIBRARY} ${C3TO_ROSLZ4_LIBRARY})

foreach(program c3to_planner_node c3to_mapping_node c3to_sim_node c3to_replay)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE c3to_ros)
  install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
# The nodes link the planner and the loop core (c3to_ros); c3to_sim only where the program reads a
# ground truth from a file: the sim node (scenario files and the simulated LiDAR), the replay
# (the scenario whose truth a flight is measured against) and the planner node (its ~world, a
# world YAML, mesh or OctoMap served to analytic_field). The mapping node links neither c3to_sim
# nor c3to_bench (tests/ros: ros_node_dependencies).
foreach(program c3to_planner_node c3to_sim_node c3to_replay)
  target_link_libraries(${program} PRIVATE c3to_sim)
endforeach()
install(DIRECTORY launch DESTINATION ${CMAKE_INSTALL_DATADIR}/c3to)
# roslaunch finds programs by package: bin/ is package "c3to" (ROS_PACKAGE_PATH=<build>/bin).
configure_file(package.xml.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/package.xml @ONLY)
