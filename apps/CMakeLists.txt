add_subdirectory(c3to)
if(C3TO_WITH_ROS)
  add_subdirectory(ros)
endif()
