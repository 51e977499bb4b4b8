#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "homesight/types/scores.h"

namespace homesight {

// A recognised candidate: what it is, how sure, and where it stands in the map.
struct Detection {
  int segment = -1;   // index into the frame's Segments
  std::string label;  // "" = unknown
  float confidence = 0.0f;
  Scores scores;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // map frame, metres
  std::size_t point_count = 0;
};
HOMESIGHT_TYPE_NAME(Detection, "Detection");
using Detections = std::vector<Detection>;
HOMESIGHT_TYPE_NAME(Detections, "Detections");

Json to_json(const Detection& d);

}  // namespace homesight
