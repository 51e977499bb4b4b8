#pragma once
// The inner loops of the RANSAC plane fit (ransac_plane, algorithms/plane_fit.h), which floor
// calibration and wall removal (thesis §4.3.3, Algorithm 2) run: a point within `threshold` of a
// plane is an inlier — the rule for one point, and over coordinate arrays the count (scoring a
// hypothesis), the least-squares sums of the inliers (the refit) and the split into inliers and
// outliers, each with the plain scalar loop it is tested against
// (tests/plugins/segmentation/test_kernel_plane_inliers.cpp).
#include <cmath>
#include <cstddef>

#include "algorithms/plane_fit.h"
#include "kernels/range_band.h"

namespace homesight::seg {

// |a·x + b·y + c·z + d| ≤ threshold; false for NaN.
inline bool is_inlier(const PlaneF& pl, float x, float y, float z, float threshold) {
  return std::fabs(pl.height(x, y, z)) <= threshold;
}

// Points [0, n) of the arrays that are inliers.
std::size_t count_inliers(const float* x, const float* y, const float* z, std::size_t n, const PlaneF& pl,
                          float threshold);
std::size_t count_inliers_reference(const float* x, const float* y, const float* z, std::size_t n, const PlaneF& pl,
                                    float threshold);

// Adds the inliers among points [0, n) to `sums`, in order. Inline: RANSAC's refit runs it once
// per plane, and inside ransac_plane the sums stay in registers.
inline void add_inliers(const float* x, const float* y, const float* z, std::size_t n, const PlaneF& pl,
                        float threshold, PlaneAccumulator& sums) {
  PlaneAccumulator a = sums;
  for (std::size_t k = 0; k < n; ++k)
    if (is_inlier(pl, x[k], y[k], z[k], threshold)) a.add(x[k], y[k], z[k]);
  sums = a;
}
void add_inliers_reference(const float* x, const float* y, const float* z, std::size_t n, const PlaneF& pl,
                           float threshold, PlaneAccumulator& sums);

// Where a split writes one side: index and, unless x is null, the coordinates.
struct PointArrays {
  int* index;
  float *x, *y, *z;
};
// Points [0, n) (`index`, `x`, `y`, `z`), in order, into `in` (the inliers) and `out` (the
// others); returns how many are in. The kernel writes every point to both sides and keeps it on
// its own, so each side needs a spare slot: room for inliers + 1 and n − inliers + 1 points.
std::size_t split_inliers(const int* index, const float* x, const float* y, const float* z, std::size_t n,
                          const PlaneF& pl, float threshold, const PointArrays& in, const PointArrays& out);
// The same, a point at a time and to its side only (no spare slots needed).
std::size_t split_inliers_reference(const int* index, const float* x, const float* y, const float* z, std::size_t n,
                                    const PlaneF& pl, float threshold, const PointArrays& in, const PointArrays& out);

}  // namespace homesight::seg
