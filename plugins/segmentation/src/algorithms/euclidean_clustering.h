#pragma once
#include <Eigen/Core>
#include <vector>

#include "algorithms/plane_fit.h"

namespace homesight::seg {

// Thesis §4.3.5: Euclidean clustering — single linkage: two points are in one cluster when a
// chain of points joins them with every step shorter than `tolerance` (what
// pcl::EuclideanClusterExtraction computes). The points are floor-projected (eq. 4.1), so the
// search runs on a 2-D grid of tolerance-sized cells in the plane's coordinates; points off the
// plane are measured in 3-D all the same. Returns groups of point numbers (ascending within a
// group), largest group first, ties by first member.
std::vector<std::vector<int>> euclidean_clusters(const std::vector<Eigen::Vector3f>& points,
                                                 const PlaneCoefficients& plane, double tolerance);

}  // namespace homesight::seg
