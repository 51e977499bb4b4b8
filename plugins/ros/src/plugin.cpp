// The ros plugin: io.rosbag, ROS 1 bags as posed Frames.
#include "homesight/plugin.h"
#include "homesight/registry.h"

namespace homesight::rosio {
void register_rosbag_reader(Registry& r);
}

namespace {
void register_ros(homesight::Registry& r) { homesight::rosio::register_rosbag_reader(r); }
}  // namespace

HOMESIGHT_PLUGIN("ros", "0.1.0", register_ros)
