# The mapping node's change stream off the ROS graph: what applying each update costs a planner's
# copy of the field, against reloading the whole map file (docs/ros.md quotes it).
add_executable(field_changes_bench field_changes_bench.cpp)
target_link_libraries(field_changes_bench PRIVATE c3to_framework CLI11::CLI11 nlohmann_json::nlohmann_json)
