# The ros plugin (ros.bag) and the `homesight bag` / `homesight ros` commands, built only when
# Debian's ROS 1 packages are installed (scripts/setup.sh installs them). Without them the rest of
# homesight builds as before, and the ROS tests skip.
option(HOMESIGHT_ROS "Build the ROS 1 plugin and commands when the packages are found" ON)
if(NOT HOMESIGHT_ROS)
  message(STATUS "homesight: ROS 1 support off (HOMESIGHT_ROS=OFF); ros.bag, `homesight bag` and `homesight ros` are not built")
  return()
endif()
find_package(PkgConfig QUIET)
set(homesight_ros_missing "")
if(PkgConfig_FOUND)
  pkg_check_modules(HOMESIGHT_ROS QUIET IMPORTED_TARGET roscpp tf2 tf2_ros rostime roscpp_serialization console_bridge)
endif()
if(NOT HOMESIGHT_ROS_FOUND)
  list(APPEND homesight_ros_missing "roscpp/tf2/tf2_ros (pkg-config: ros-core-dev, libtf2-dev, libtf2-ros-dev)")
endif()
find_library(HOMESIGHT_ROSBAG_STORAGE_LIB rosbag_storage)
find_library(HOMESIGHT_ROSLZ4_LIB roslz4)
find_path(HOMESIGHT_ROSBAG_INCLUDE rosbag/bag.h)
# Debian installs pluginlib's headers one level down (/usr/include/pluginlib/pluginlib/...), and so
# class_loader, rcpputils, rcutils and ament_index_cpp, which rosbag/bag.h pulls in through <pluginlib/class_loader.hpp>.
set(homesight_ros_nested_includes "")
foreach(pair pluginlib:class_loader.hpp class_loader:multi_library_class_loader.hpp rcpputils:shared_library.hpp
             rcutils:shared_library.h ament_index_cpp:get_package_prefix.hpp)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 dir)
  list(GET pair 1 header)
  find_path(HOMESIGHT_${dir}_INCLUDE ${dir}/${header} PATH_SUFFIXES ${dir})
  if(HOMESIGHT_${dir}_INCLUDE)
    list(APPEND homesight_ros_nested_includes ${HOMESIGHT_${dir}_INCLUDE})
  else()
    list(APPEND homesight_ros_missing ${dir}/${header})
  endif()
endforeach()
find_path(HOMESIGHT_ROS_MSGS_INCLUDE NAMES sensor_msgs/Image.h nav_msgs/Odometry.h visualization_msgs/MarkerArray.h
          tf2_msgs/TFMessage.h)
find_path(HOMESIGHT_PCL_CONVERSIONS_INCLUDE pcl_conversions/pcl_conversions.h)
foreach(v HOMESIGHT_ROSBAG_STORAGE_LIB HOMESIGHT_ROSLZ4_LIB HOMESIGHT_ROSBAG_INCLUDE
          HOMESIGHT_ROS_MSGS_INCLUDE HOMESIGHT_PCL_CONVERSIONS_INCLUDE)
  if(NOT ${v})
    list(APPEND homesight_ros_missing ${v})
  endif()
endforeach()
foreach(h sensor_msgs/Image.h sensor_msgs/CameraInfo.h sensor_msgs/PointCloud2.h nav_msgs/Odometry.h
          visualization_msgs/MarkerArray.h tf2_msgs/TFMessage.h)
  if(HOMESIGHT_ROS_MSGS_INCLUDE AND NOT EXISTS ${HOMESIGHT_ROS_MSGS_INCLUDE}/${h})
    list(APPEND homesight_ros_missing ${h})
  endif()
endforeach()
if(homesight_ros_missing)
  string(REPLACE ";" ", " what "${homesight_ros_missing}")
  message(STATUS "homesight: ROS 1 not found (missing: ${what}); ros.bag, `homesight bag` and "
                 "`homesight ros` are not built. scripts/setup.sh installs the Debian packages.")
  return()
endif()
message(STATUS "homesight: ROS 1 found; building ros.bag, `homesight bag` and `homesight ros`")

find_package(OpenCV REQUIRED COMPONENTS core imgproc)
# Bag reading, message conversion, the tf lookups and the live node's subscriptions and messages
# (src/algorithms/bag, src/algorithms/live) as the static library homesight_ros_internals: the
# plugin (src/nodes, src/plugin.cpp), the CLI commands and the tests link it. It reuses the io
# plugin's back-projection and pose helpers (homesight_io_internals, a static library), so a bag
# frame is built exactly as io.rgbd builds one.
homesight_add_template_plugin(ros
  INTERNALS_LIBS homesight_io_internals PkgConfig::HOMESIGHT_ROS ${HOMESIGHT_ROSBAG_STORAGE_LIB} ${HOMESIGHT_ROSLZ4_LIB} ${OpenCV_LIBS})
target_include_directories(homesight_ros_internals SYSTEM PUBLIC ${HOMESIGHT_ROSBAG_INCLUDE} ${homesight_ros_nested_includes}
  ${HOMESIGHT_ROS_MSGS_INCLUDE} ${HOMESIGHT_PCL_CONVERSIONS_INCLUDE} ${OpenCV_INCLUDE_DIRS})
# Tests that link the internals compile their ROS parts only with this.
target_compile_definitions(homesight_ros_internals PUBLIC HOMESIGHT_WITH_ROS=1)

# The commands, and the ros.live source node that only `homesight ros` registers (src/cli), are
# compiled into the homesight program (framework/src/cli dispatches to them when
# HOMESIGHT_WITH_ROS is defined).
file(GLOB ros_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
target_sources(homesight PRIVATE ${ros_cli_sources})
target_link_libraries(homesight PRIVATE homesight_ros_internals)
target_compile_definitions(homesight PRIVATE HOMESIGHT_WITH_ROS=1)
