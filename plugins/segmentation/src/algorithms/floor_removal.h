#pragma once
// Thesis §4.3.3, Algorithm 1: floor removal against the calibrated floor plane.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "algorithms/integral_normals.h"
#include "algorithms/plane_fit.h"
#include "algorithms/point_set.h"
#include "algorithms/settings.h"
#include "kernels/floor_split.h"
#include "kernels/floor_support.h"

namespace homesight::seg {

// Step 1: the candidates for re-estimating the floor — points within `band` of the calibrated
// plane (range_band_marks, kernels/range_band.h, with no distance limit: `points` are filtered
// already; indices into view, ascending, a subset of `points`). Over a frame's pixels,
// mark_range (distance_filter.h) marks them with the distance filter in the same pass.
std::vector<int> floor_band(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& calibrated,
                            double band);

// Step 2: of the band points, those whose normal agrees with the calibrated floor normal
// (n · n_floor > normal_dot) estimate the plane by PCA when there are more than min_points of
// them; otherwise the calibrated plane stands (kernels/floor_support.h). `normal_at(i, n)` gives
// the normal of point i (false when it has none).
template <class NormalAt>
FloorPlane refine_floor(const CloudView& view, const std::vector<int>& band, const PlaneCoefficients& calibrated,
                        const FloorSettings& s, NormalAt&& normal_at) {
  PlaneAccumulator acc;
  if (band.size() > std::size_t(std::max<long long>(0, s.min_points))) {  // else the support is unused
    // The band's normals listed a chunk at a time, for the kernel the composite's rows use too.
    constexpr std::size_t kChunk = 256;
    float nx[kChunk], ny[kChunk], nz[kChunk];
    std::uint8_t ok[kChunk];
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    for (std::size_t c0 = 0; c0 < band.size(); c0 += kChunk) {
      const std::size_t m = std::min(kChunk, band.size() - c0);
      for (std::size_t k = 0; k < m; ++k) {
        ok[k] = normal_at(band[c0 + k], n);
        nx[k] = n[0], ny[k] = n[1], nz[k] = n[2];
      }
      add_floor_support(view.points, BandNormals{band.data() + c0, nx, ny, nz, ok, m}, calibrated.head<3>(),
                        float(s.normal_dot), acc);
    }
  }
  return floor_from_support(acc, band.size(), calibrated, s);
}

// Step 2 over one row of a normals scan: the row's band pixels (mark == kInBand) listed, their
// normals computed four at a time, the agreeing ones added to `support` in column order (the
// order refine_floor adds them: add_floor_support). `points` and `mark` are the row's.
void add_band_support(const NormalRow& sums, const pcl::PointXYZRGBA* points, const std::uint8_t* mark, int width,
                      const Eigen::Vector3f& floor_normal, float min_dot, RowNormals& normals,
                      PlaneAccumulator& support);

// Step 3: split `points` by their height above the (refined) floor: at most `margin` above it
// (or below it) is floor, above `max_height` is removed, the rest remains (floor_split_marks,
// kernels/floor_split.h, over the listed points).
struct FloorSplit {
  std::vector<int> floor, high, remaining;  // ascending
};
FloorSplit split_by_floor(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& floor,
                          const FloorSettings& s);
// The same over a frame's marked pixels (mark != kOut; `in_range` of them): floor pixels
// labelled kFloor, the counts of floor and high points in `counts`, the remaining points
// gathered. No `floor`: every point in range remains.
PointSet split_marked(const CloudView& view, const std::uint8_t* mark, std::size_t in_range,
                      const PlaneCoefficients* floor, const FloorSettings& s, std::uint8_t* labels,
                      SplitCounts& counts);

}  // namespace homesight::seg
