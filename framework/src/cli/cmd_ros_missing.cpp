// `homesight bag` and `homesight ros` without ROS: this build found no ROS 1 packages at configure time, so the
// command (compiled in from plugins/ros/src/cli/ when they are found) says so instead.
#ifndef HOMESIGHT_WITH_ROS
#include <iostream>

#include "cli.h"

namespace homesight::cli {

namespace {
int no_ros() {
  std::cerr << "error: this homesight was built without ROS 1 support (the ROS packages were not found when CMake "
               "configured it); run scripts/setup.sh, which installs them, then reconfigure (cmake build)\n";
  return kExitFailure;
}
}  // namespace

int cmd_bag(Args&, const std::vector<std::string>&) { return no_ros(); }
int cmd_ros(Args&, const std::vector<std::string>&) { return no_ros(); }

}  // namespace homesight::cli
#endif
