#pragma once
// The parameters of the geometric segmentation, with the thesis' values (Table 4.1) as
// defaults. The nodes declare them from here (nodes/table41.cpp), so the chain and the composite
// node cannot drift apart.
#include <cstdint>

namespace homesight::seg {

struct DistanceSettings {     // §4.3.2
  double max_distance = 3.0;  // m, along the optical axis (z)
};

struct NormalSettings {  // §3.3.4, average 3-D gradient
  double depth_change_factor = 0.02;
  double smoothing = 10.0;  // px, the averaging window
};

struct FloorSettings {           // §4.3.3, Algorithm 1
  double band = 0.05;            // m, around the calibrated plane
  double normal_dot = 0.98;      // min normal · floor normal
  long long min_points = 25000;  // more than this → re-estimate the plane by PCA
  double margin = 0.035;         // m, removed above the plane
  double max_height = 2.0;       // m, removed above this height
};

struct WallSettings {            // §4.3.3, Algorithm 2
  double threshold = 0.05;       // m, RANSAC inlier distance
  long long min_points = 50000;  // a plane must have more inliers than this
  double max_dot = 0.05;         // |normal · floor normal| below this → a wall
  // Not in the thesis: a vertical plane with more than this share of its inliers' count seen
  // *behind* it is an object's face (a sofa back, a cabinet front), not a wall. 1 = Algorithm 2.
  double max_behind = 0.05;
  int max_planes = 10;      // not in the thesis: a safety bound on the loop
  int iterations = 200;     // not in the thesis: RANSAC hypotheses per plane
  int score_sample = 2000;  // not in the thesis: points scoring each hypothesis
  std::uint64_t seed = 42;
};

struct VoxelSettings {  // §4.3.4
  double leaf = 0.02;   // m
};

struct ClusterSettings {    // §4.3.5
  double tolerance = 0.05;  // m, between floor-projected voxels
};

struct RejectSettings {  // §4.3.6
  long long min_voxels = 100;
  long long max_voxels = 10000;
  double border_margin = 0.10;  // m, to the field of view's side planes
};

struct GeometricSettings {
  DistanceSettings distance;
  NormalSettings normals;
  FloorSettings floor;
  WallSettings walls;
  VoxelSettings voxels;
  ClusterSettings cluster;
  RejectSettings reject;
};

}  // namespace homesight::seg
