#include "algorithms/floor_removal.h"

#include <cmath>

namespace homesight::seg {

std::vector<int> floor_band(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& calibrated,
                            double band) {
  std::vector<int> out;
  out.reserve(points.size());
  const float b = float(band);
  for (int i : points)
    if (std::fabs(signed_distance(calibrated, view.points[i])) < b) out.push_back(i);
  return out;
}

FloorPlane floor_from_support(const PlaneAccumulator& support, const PlaneCoefficients& calibrated, const FloorSettings& s) {
  FloorPlane out{calibrated, false, support.count()};
  PlaneCoefficients pca;
  if (support.count() > std::size_t(std::max<long long>(0, s.min_points)) && support.plane(pca)) {
    out.plane = orient_like(pca, calibrated.head<3>());
    out.refined = true;
  }
  return out;
}

FloorSplit split_by_floor(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& floor,
                          const FloorSettings& s) {
  FloorSplit out;
  out.remaining.reserve(points.size());
  const float margin = float(s.margin), top = float(s.max_height);
  for (int i : points) {
    const float h = signed_distance(floor, view.points[i]);
    if (h <= margin) out.floor.push_back(i);
    else if (h > top) out.high.push_back(i);
    else out.remaining.push_back(i);
  }
  return out;
}

}  // namespace homesight::seg
