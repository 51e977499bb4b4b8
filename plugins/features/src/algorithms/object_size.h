#pragma once
// The object size that SPRH divides distances by (thesis §5.3.4: the largest distance between
// two of the object's points). Exact would be O(n²); we use two farthest-point sweeps: from the
// first point to the point a farthest from it, then to the point b farthest from a. |ab| is a
// lower bound of the diameter D with D/2 ≤ |ab| ≤ D (a is at least D/2 from the start by the
// triangle inequality, and b at least as far from a as the start is), exact for points on a line
// and for the corners of a box. SPRH then takes the larger of |ab| and every sampled pair's
// distance, so every normalised distance lies in [0, 1].
#include <Eigen/Core>
#include <cmath>
#include <cstddef>

namespace homesight::features {

// `point(i)` gives point i of n as an Eigen::Vector3f.
template <class PointAt>
float object_size(Eigen::Index n, PointAt point) {
  if (n < 2) return 0.0f;
  auto farthest = [&](const Eigen::Vector3f& from, float& squared) {
    Eigen::Index best = 0;
    squared = -1.0f;
    for (Eigen::Index i = 0; i < n; ++i) {
      const float d = (point(i) - from).squaredNorm();
      if (d > squared) squared = d, best = i;
    }
    return best;
  };
  float squared = 0.0f;
  const Eigen::Index a = farthest(point(0), squared);
  farthest(point(a), squared);
  return std::sqrt(squared);
}

// The same sweeps over points given as coordinate arrays (SPRH's surflets), 64 points at a time:
// a block's squared distances vectorise, and only a block holding a farther point than any so far
// is searched for it, in order — so the result is the loop's above, bit for bit
// (object_size.cpp).
float object_size(const float* x, const float* y, const float* z, std::size_t n);

inline float object_size(const Eigen::Matrix3Xf& points) {
  return object_size(points.cols(), [&](Eigen::Index i) { return Eigen::Vector3f(points.col(i)); });
}

}  // namespace homesight::features
