# The bag-reading bench links the ros plugin's internals (BagSource) when ROS 1 was found;
# without it the program only says so.
if(TARGET homesight_ros_internals)
  target_link_libraries(${target} PRIVATE homesight_ros_internals)
endif()
