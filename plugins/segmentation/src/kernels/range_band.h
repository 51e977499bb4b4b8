#pragma once
// Per-pixel kernels of the distance filter (thesis §4.3.2) and of Algorithm 1 step 1 (§4.3.3):
// the rules themselves, for one point, and the loop over a run of pixels (vectorised) with the
// plain scalar loop it is tested against (tests/plugins/segmentation/test_kernel_range_band.cpp).
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "homesight/kernels/finite.h"
#include "homesight/types/frame.h"

namespace homesight::seg {

// A plane a·x + b·y + c·z + d = 0 as four floats, hoisted out of pixel loops.
struct PlaneF {
  float a = 0.f, b = 0.f, c = 0.f, d = 0.f;
  // The signed distance for a unit normal, in this order of operations everywhere.
  float height(float x, float y, float z) const { return a * x + b * y + c * z + d; }
};
inline PlaneF plane_f(const Eigen::Vector4f& c) { return PlaneF{c[0], c[1], c[2], c[3]}; }

// Thesis §4.3.2: the Kinect's depth noise grows with the square of the distance, so a point
// is kept when measured (x and y are NaN together with z in Kinect clouds, but checked) with
// 0 < z ≤ max_distance along the optical axis. z ≤ zmax is false for NaN z.
inline bool in_range(float x, float y, float z, float zmax) {
  const bool fx = kernels::finite(x), fy = kernels::finite(y);
  return (z > 0.f) & (z <= zmax) & fx & fy;
}

// Algorithm 1 step 1 (§4.3.3): a candidate for re-estimating the floor lies within `band` of the
// calibrated plane.
inline bool in_band(const PlaneF& calibrated, float x, float y, float z, float band) {
  return std::fabs(calibrated.height(x, y, z)) < band;
}

// A pixel's mark: out of range, in range, in range and in the band.
enum RangeMark : std::uint8_t { kOut = 0, kInRange = 1, kInBand = 2 };

struct RangeCounts {
  std::size_t in_range = 0, band = 0;
};

// Pixels [0, n) of `points`: mark[i] (RangeMark) and the label the pixel starts with, kInvalid
// (not finite), kTooFar (finite, out of range) or kRejected (in range: what no later stage
// claims). `band` 0 gives an empty band. Counts of the run.
RangeCounts range_band_marks(const pcl::PointXYZRGBA* points, std::size_t n, float zmax, const PlaneF& calibrated,
                             float band, std::uint8_t* mark, std::uint8_t* labels);
// The same, one branch at a time: the reference the kernel must equal.
RangeCounts range_band_marks_reference(const pcl::PointXYZRGBA* points, std::size_t n, float zmax,
                                       const PlaneF& calibrated, float band, std::uint8_t* mark, std::uint8_t* labels);

}  // namespace homesight::seg
