#pragma once
// Object candidates found in a frame: point indices into the frame's cloud plus what later
// stages need without touching the points again.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "homesight/json.h"
#include "homesight/value.h"

namespace homesight {

struct BoundingBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive pixel rectangle; empty when x1 < x0
  bool empty() const { return x1 < x0 || y1 < y0; }
};

struct Segment {
  std::vector<int> indices;                            // into Frame::cloud, full resolution
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // camera frame, metres
  BoundingBox bbox;                                    // image rectangle (organized frames)
  // -1, or: this segment is a part of segment `part_of` of the same list, made to teach a
  // classifier how the object looks when cut (segmentation.partial_views); it is not a candidate.
  int part_of = -1;
  std::size_t point_count() const { return indices.size(); }
};
using Segments = std::vector<Segment>;
HOMESIGHT_TYPE_NAME(Segments, "Segments");

Json to_json(const Segment& s);  // point count, centroid, bbox

}  // namespace homesight
