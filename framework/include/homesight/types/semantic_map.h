#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "homesight/types/scores.h"

namespace homesight {

// The robot's map of recognised objects (thesis figure 1-2), as multi-view fusion maintains it.
struct MapObject {
  int id = -1;
  std::string label;                                   // "" = unknown, "undecided" on a tie
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // map frame, metres
  std::size_t views = 0;
  Scores scores;
  std::vector<std::size_t> sector_views;  // views per sector (empty when not sector-based)
};

struct SemanticMap {
  std::string sequence;
  std::vector<MapObject> objects;
};
HOMESIGHT_TYPE_NAME(SemanticMap, "SemanticMap");

Json to_json(const SemanticMap& m);

}  // namespace homesight
