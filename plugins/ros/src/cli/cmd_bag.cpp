// homesight bag BAG: what a user checks first about a recording — its topics, their message
// types, counts and rates, and the span of time it covers.
#include <cstdio>
#include <iostream>

#include "algorithms/bag/bag_source.h"
#include "cli/cli.h"
#include "homesight/error.h"

namespace homesight::cli {

namespace {
const char* kBagUsage = R"(usage: homesight bag BAG

Lists a ROS 1 bag's topics with their message types, message counts and mean rates (from the
receipt times), and the bag's start, end and duration: the topic names ros.bag's color_topic,
depth_topic, info_topic, cloud_topic and odom_topic take (docs/ros.md).
Exit 0 ok, 2 when BAG is missing or not a bag.
)";
}  // namespace

int cmd_bag(Args& args, const std::vector<std::string>& /*plugin_dirs*/) {
  if (args.help()) {
    std::cout << kBagUsage;
    return kExitOk;
  }
  const auto pos = args.positional();
  if (pos.size() != 1) {
    std::cerr << kBagUsage;
    return kExitConfig;
  }
  const rosio::BagInfo info = rosio::inspect_bag(pos[0]);
  std::size_t width = 5, type_width = 4;
  for (const auto& t : info.topics)
    width = std::max(width, t.name.size()), type_width = std::max(type_width, t.type.size());
  char line[512];
  std::printf("bag:      %s (%.1f MB)\n", info.path.c_str(), double(info.bytes) / 1e6);
  std::printf("start:    %.6f s\nend:      %.6f s\nduration: %.3f s\nmessages: %zu\n\n", info.start, info.end,
              info.end - info.start, info.messages);
  std::snprintf(line, sizeof line, "%-*s  %-*s  %8s  %9s\n", int(width), "topic", int(type_width), "type", "messages",
                "rate (Hz)");
  std::cout << line;
  for (const auto& t : info.topics) {
    std::snprintf(line, sizeof line, "%-*s  %-*s  %8zu  %9.2f\n", int(width), t.name.c_str(), int(type_width),
                  t.type.c_str(), t.messages, t.rate());
    std::cout << line;
  }
  std::cout.flush();
  return kExitOk;
}

}  // namespace homesight::cli
