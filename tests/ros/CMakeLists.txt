# The ROS 1 nodes and c3to replay (apps/ros/), when they are built (C3TO_WITH_ROS and ROS found).
if(NOT TARGET c3to_planner_node)
  return()
endif()

# The conversions and checks of ROS messages, without a ROS graph.
c3to_add_test(ros_convert_test SOURCES ros_convert_test.cpp LIBRARIES c3to_ros)

# What the nodes need, read from the built programs (NEEDED entries and the libraries they pull
# in): the mapping node neither the simulation (c3to_sim and through it Embree, Assimp, OctoMap)
# nor the bench; the planner node not the bench nor the closed-loop simulator. The same check on
# the sim node, which needs Embree, must report it: the check can fail.
set(node_dependencies ${CMAKE_CURRENT_SOURCE_DIR}/node_dependencies.sh)
add_test(NAME ros.mapping_node_dependencies
         COMMAND bash ${node_dependencies} $<TARGET_FILE:c3to_mapping_node>
                 libc3to_bench libc3to_flight_sim libc3to_sim libembree3 libassimp liboctomap liboctomath)
add_test(NAME ros.planner_node_dependencies
         COMMAND bash ${node_dependencies} $<TARGET_FILE:c3to_planner_node> libc3to_bench libc3to_flight_sim)
add_test(NAME ros.node_dependencies_reports_a_needed_library
         COMMAND bash ${node_dependencies} $<TARGET_FILE:c3to_sim_node> libembree3)
set_tests_properties(ros.node_dependencies_reports_a_needed_library PROPERTIES
                     PASS_REGULAR_EXPRESSION "FAIL: c3to_sim_node needs libembree3")

# A real ROS graph: roscore on a free port, the nodes as processes, the simulated vehicle.
set(ros_programs c3to c3to_planner_node c3to_mapping_node c3to_sim_node c3to_replay c3to_plugin_voxel_esdf_field
                 c3to_plugin_ceres_solver c3to_plugin_quintic_polynomial c3to_plugin_goal_selectors c3to_plugin_octomap_field)
add_dependencies(ros_convert_test ${ros_programs})
foreach(mode flight malformed stale)
  add_test(NAME ros.graph_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros_graph_test.sh ${mode} ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/graph_${mode})
  # A closed loop of four processes in real time: on two cores it shares them with no other test.
  set_tests_properties(ros.graph_${mode} PROPERTIES TIMEOUT 240 RUN_SERIAL ON)
endforeach()
# The same flight on voxel ESDF changes (the planner updates its ESDF from the changed blocks).
add_test(NAME ros.graph_flight_voxel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros_graph_test.sh flight ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/graph_flight_voxel
                 ${PROJECT_SOURCE_DIR}/examples/pipelines/flight_voxel.yaml)
set_tests_properties(ros.graph_flight_voxel PROPERTIES TIMEOUT 240 RUN_SERIAL ON)
if(NOT TARGET c3to_plugin_siren_field)
  return()
endif()
# The paper's layout: the SIREN trained in the mapping node (from the surveyed prior map, with its
# voxel teacher), reloaded from TorchScript snapshot files by the planner (~transport: files:
# the test of the file mode).
add_test(NAME ros.graph_flight_siren
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros_graph_test.sh flight ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/graph_flight_siren
                 ${PROJECT_SOURCE_DIR}/examples/pipelines/flight_siren_voxel.yaml prior files)
set_tests_properties(ros.graph_flight_siren PROPERTIES TIMEOUT 480 RUN_SERIAL ON)
add_dependencies(ros_convert_test c3to_plugin_siren_field)
