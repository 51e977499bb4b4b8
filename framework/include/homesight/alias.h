#pragma once
// Deprecated node type names that still load. A plugin that renames a node type (to follow the
// rule that a node type's prefix is its plugin's name) registers the old name as an alias:
//   r.node<RosbagReader>("ros.bag");
//   alias_node(r, "io.rosbag", "ros.bag");
// Every lookup of the old name (Registry::find_node and create: a pipeline's `type:`, a
// NodeHarness, `homesight inspect`) then resolves to the new type, and the first one in the
// process prints one line on stderr:
//   warning: node type 'io.rosbag' is deprecated; use 'ros.bag'
// Registry::node_types() lists only the new name. An alias is refused, like a second node, when
// the old name is taken.
#include <string>
#include <utility>
#include <vector>

#include "homesight/registry.h"

namespace homesight {

void alias_node(Registry& r, const std::string& old_type, const std::string& new_type);

// The aliases registered in `r` whose new type it has: (old name, new name), sorted by old name.
std::vector<std::pair<std::string, std::string>> node_aliases(const Registry& r);

}  // namespace homesight
