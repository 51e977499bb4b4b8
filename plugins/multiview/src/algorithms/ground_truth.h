#pragma once
// Ground truth of a candidate, where the source knows it (the simulator's instance image and the
// names of the objects in its sample metadata).
#include <map>
#include <string>

#include "homesight/json.h"
#include "homesight/types/frame.h"
#include "homesight/types/segment.h"

namespace homesight::fusion {

// Object id -> name from a sample's metadata: `objects: [{id, name}]` (io.simulator) or
// `meta.objects` (io.dataset passes the whole index line).
std::map<int, std::string> object_names(const Json& meta);

// The object a segment shows: the instance covering at least `min_fraction` of its points
// (instance k = object id k - 1), by name when `names` has it, else the frame's object_label
// when it is that object, else "object <id>". -1 / "" when the frame has no instance image or
// no object covers enough of the segment (clutter, a merge of two objects).
int truth_object(const Frame& f, const Segment& s, double min_fraction);
std::string truth_label(const Frame& f, const Segment& s, const std::map<int, std::string>& names, double min_fraction);

}  // namespace homesight::fusion
