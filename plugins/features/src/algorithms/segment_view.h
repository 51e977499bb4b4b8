#pragma once
// What a feature sees of one segment: the frame, the segment, the frame's normals and the
// segment's finite points (nodes/feature_node.h builds it from a sample's inputs).
#include <cstddef>
#include <vector>

#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/segment.h"

namespace homesight::features {

// What a feature sees of one segment.
struct SegmentView {
  const Frame& frame;
  const Segment& segment;
  const Normals* normals;   // the frame's normals (same size as the cloud), or null
  std::vector<int> points;  // the segment's indices whose x, y, z are finite
  std::size_t sample_index;
  std::size_t segment_index;
};

}  // namespace homesight::features
