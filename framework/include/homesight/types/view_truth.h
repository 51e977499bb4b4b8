#pragma once
// The ground truth of one sample that a classifier learns from: the object it shows and, per
// segment, how much of that object the segment holds. A few bytes per segment instead of a 10 MB
// frame, so it can be cached and a refit need not render the training set again.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/value.h"

namespace homesight {

struct SegmentTruth {
  // Pixels of the sample's object (instance image) among the segment's indices.
  std::uint64_t object_pixels = 0;
  // The share of the object's measured pixels (finite depth) that the segment holds; 1 without
  // an instance image.
  double coverage = 1.0;
};

struct ViewTruth {
  std::string object_label;    // empty: unknown
  int object_id = -1;          // instance id in the instance image (pixel value id + 1), -1: none
  bool has_instances = false;  // object_id >= 0 and the frame had an instance image
  double viewing_angle = std::numeric_limits<double>::quiet_NaN();  // radians
  double distance = std::numeric_limits<double>::quiet_NaN();       // camera to object, metres
  std::vector<SegmentTruth> segments;  // one per segment of the segments it was made for, in order
};
HOMESIGHT_TYPE_NAME(ViewTruth, "ViewTruth");

Json to_json(const ViewTruth& t);

}  // namespace homesight
