#pragma once
// Algorithm 1 step 2 (thesis §4.3.3), the floor re-estimate: of the points near the calibrated
// plane, those whose normal agrees with it are the support of a PCA plane. The rule for one
// point, the loop over a list of band points (branch-free) with the plain scalar loop it is
// tested against (tests/plugins/segmentation/test_kernel_floor_support.cpp), and the plane the
// support gives. The chain (refine_floor, segmentation.floor_removal) and the composite
// (add_band_support, segmentation.geometric) both go through these, so they agree bit for bit.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "algorithms/plane_fit.h"
#include "algorithms/settings.h"
#include "homesight/types/frame.h"

namespace homesight::seg {

// A band point's normal agrees with the floor's: n · n_floor > normal_dot (written out, in this
// order of operations).
inline bool floor_like(float nx, float ny, float nz, const Eigen::Vector3f& floor_normal, float min_dot) {
  return nx * floor_normal[0] + ny * floor_normal[1] + nz * floor_normal[2] > min_dot;
}

// n band points: point k is points[index[k]], its normal (nx[k], ny[k], nz[k]) when ok[k] != 0
// (else the normal is not read for the result).
struct BandNormals {
  const int* index;
  const float *nx, *ny, *nz;
  const std::uint8_t* ok;
  std::size_t n;
};

// Adds the band points with an agreeing normal to `support`, in list order.
void add_floor_support(const pcl::PointXYZRGBA* points, const BandNormals& band, const Eigen::Vector3f& floor_normal,
                       float min_dot, PlaneAccumulator& support);
// The same, one branch at a time: the reference the kernel must equal.
void add_floor_support_reference(const pcl::PointXYZRGBA* points, const BandNormals& band,
                                 const Eigen::Vector3f& floor_normal, float min_dot, PlaneAccumulator& support);

struct FloorPlane {
  PlaneCoefficients plane;
  bool refined = false;     // false: too few floor points seen, the calibrated plane is kept
  std::size_t support = 0;  // band points with an agreeing normal
};
// The plane Algorithm 1 ends with: the PCA plane of the support, oriented like the calibrated
// one, when more than min_points band points have an agreeing normal; else the calibrated plane.
// A band of no more than min_points (`band_points`) cannot do so: the support is then unused.
FloorPlane floor_from_support(const PlaneAccumulator& support, std::size_t band_points,
                              const PlaneCoefficients& calibrated, const FloorSettings& s);

}  // namespace homesight::seg
