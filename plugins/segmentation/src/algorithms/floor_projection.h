#pragma once
#include <Eigen/Core>
#include <vector>

#include "algorithms/plane_fit.h"

namespace homesight::seg {

// Thesis eq. 4.1: the orthogonal projection of p onto the floor plane (n, d),
// p' = p − (n·p + d) n. Objects standing side by side stay apart, while an object's parts that
// the camera sees disconnected (a chair's seat and legs) fall together.
inline Eigen::Vector3f project_to_plane(const Eigen::Vector3f& p, const PlaneCoefficients& plane) {
  const Eigen::Vector3f n = plane.head<3>();
  return p - (n.dot(p) + plane[3]) * n;
}
std::vector<Eigen::Vector3f> project_to_plane(const std::vector<Eigen::Vector3f>& points,
                                              const PlaneCoefficients& plane);

}  // namespace homesight::seg
