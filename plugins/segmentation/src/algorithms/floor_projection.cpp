#include "algorithms/floor_projection.h"

namespace homesight::seg {

std::vector<Eigen::Vector3f> project_to_plane(const std::vector<Eigen::Vector3f>& points,
                                              const PlaneCoefficients& plane) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(project_to_plane(p, plane));
  return out;
}

}  // namespace homesight::seg
