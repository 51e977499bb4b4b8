// The ros plugin: ros.bag, ROS 1 bags as posed Frames (io.rosbag, its old name, still loads).
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::rosio::register_<part>).
#define ROS_PARTS(X) X(rosbag_reader)  // ros.bag (alias io.rosbag)
HOMESIGHT_PLUGIN_PARTS(homesight::rosio, register_ros, ROS_PARTS)

HOMESIGHT_PLUGIN("ros", "0.1.0", register_ros)
