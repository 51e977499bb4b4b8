#pragma once
// The per-frame answer of a multi-view node for each candidate: which map object it joined and
// what that object is now. The fusion plugin registers the type (JSON for taps); the shared
// Detections output carries the same decisions without the object ids.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/value.h"

namespace homesight::fusion {

struct ViewDecision {
  int segment = -1;   // index into the frame's Segments
  int object = -1;    // id of the map object the candidate joined
  int sector = -1;    // the sector it was seen from (multiview.sectors), else -1
  std::string label;  // the object's label after this frame ("" unknown, "undecided" on a tie)
  float confidence = 0.f;
  std::string view_label;                              // what this view alone says (same rule)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // the candidate's centroid, map frame, metres
  std::size_t point_count = 0;
};

struct ViewDecisions {
  std::string sequence;
  std::vector<ViewDecision> views;  // in segment order
};

Json to_json(const ViewDecision& d);

}  // namespace homesight::fusion

namespace homesight {
HOMESIGHT_TYPE_NAME(fusion::ViewDecisions, "ViewDecisions");
}
