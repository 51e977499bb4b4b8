#pragma once
// Thesis §4.3.3, Algorithm 1: floor removal against the calibrated floor plane.
#include <vector>

#include "algorithms/integral_normals.h"
#include "algorithms/plane_fit.h"
#include "algorithms/point_set.h"
#include "algorithms/settings.h"
#include "kernels/floor_split.h"

namespace homesight::seg {

// Step 1: the candidates for re-estimating the floor — points within `band` of the calibrated
// plane (in_band(), kernels/range_band.h; indices into view, ascending, a subset of `points`).
// Over a frame's pixels, mark_range (distance_filter.h) marks them with the distance filter.
std::vector<int> floor_band(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& calibrated,
                            double band);

// Step 2: of the band points, those whose normal agrees with the calibrated floor normal
// (n · n_floor > normal_dot) estimate the plane by PCA when there are more than min_points of
// them; otherwise the calibrated plane stands. `normal_at(i, n)` gives the normal of point i
// (false when it has none).
struct FloorPlane {
  PlaneCoefficients plane;
  bool refined = false;   // false: too few floor points seen, the calibrated plane is kept
  std::size_t support = 0;  // band points with an agreeing normal
};
// The plane Algorithm 1 ends with, from the sums of the band points with an agreeing normal.
FloorPlane floor_from_support(const PlaneAccumulator& support, const PlaneCoefficients& calibrated, const FloorSettings& s);

// A band point's normal agrees with the floor's: n · n_floor > normal_dot (written out, so the
// composite's unrolled loop and the chain compute it alike).
inline bool floor_like(float nx, float ny, float nz, const Eigen::Vector3f& floor_normal, float min_dot) {
  return nx * floor_normal[0] + ny * floor_normal[1] + nz * floor_normal[2] > min_dot;
}

template <class NormalAt>
FloorPlane refine_floor(const CloudView& view, const std::vector<int>& band, const PlaneCoefficients& calibrated,
                        const FloorSettings& s, NormalAt&& normal_at) {
  PlaneAccumulator acc;
  if (band.size() <= std::size_t(std::max<long long>(0, s.min_points)))  // cannot be exceeded
    return FloorPlane{calibrated, false, 0};
  const Eigen::Vector3f nf = calibrated.head<3>();
  const float min_dot = float(s.normal_dot);
  Eigen::Vector3f n;
  for (int i : band) {
    if (!normal_at(i, n) || !floor_like(n[0], n[1], n[2], nf, min_dot)) continue;
    const auto& p = view.points[i];
    acc.add(p.x, p.y, p.z);
  }
  return floor_from_support(acc, calibrated, s);
}

// Step 2 over one row of a normals scan: the row's band pixels (mark == kInBand) listed, their
// normals computed four at a time, the agreeing ones added to `support` in column order (the
// order refine_floor adds them). `points` and `mark` are the row's.
void add_band_support(const NormalRow& sums, const pcl::PointXYZRGBA* points, const std::uint8_t* mark, int width,
                      const Eigen::Vector3f& floor_normal, float min_dot, RowNormals& normals, PlaneAccumulator& support);

// Step 3: split `points` by their height above the (refined) floor: at most `margin` above it
// (or below it) is floor, above `max_height` is removed, the rest remains (is_floor(), is_high():
// kernels/floor_split.h).
struct FloorSplit {
  std::vector<int> floor, high, remaining;  // ascending
};
FloorSplit split_by_floor(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& floor,
                          const FloorSettings& s);
// The same over a frame's marked pixels (mark != kOut; `in_range` of them): floor pixels
// labelled kFloor, the counts of floor and high points in `counts`, the remaining points
// gathered. No `floor`: every point in range remains.
PointSet split_marked(const CloudView& view, const std::uint8_t* mark, std::size_t in_range, const PlaneCoefficients* floor,
                      const FloorSettings& s, std::uint8_t* labels, SplitCounts& counts);

}  // namespace homesight::seg
