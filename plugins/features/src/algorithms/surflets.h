#pragma once
// A segment's surflets (oriented points: position and unit normal) one array per coordinate,
// for SPRH: its pairs read them at random, and in place a segment's points lie spread over the
// frame's 10 MB cloud and 5 MB of normals. The same surflets as SurfacePoints, in its order.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/segment_view.h"

namespace homesight::features {

class Surflets {
 public:
  // With the frame's normals: the segment's points whose normal is usable, read in one pass.
  // Without: the normals SurfacePoints estimates on the segment (`normal_radius`). The arrays
  // live in `storage` (grown as needed, kept by the caller from segment to segment: fresh
  // memory of this size costs page faults that dwarf the feature).
  Surflets(const SegmentView& s, double normal_radius, std::vector<float>& storage);

  std::size_t size() const { return n_; }
  Eigen::Vector3f point(std::size_t k) const { return Eigen::Vector3f(x_[k], y_[k], z_[k]); }
  const float* x() const { return x_; }
  const float* y() const { return y_; }
  const float* z() const { return z_; }

  // The surflets `index[0 .. count)` into a batch's arrays.
  void gather(const std::uint32_t* index, std::size_t count, float* px, float* py, float* pz, float* nx, float* ny,
              float* nz) const {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = index[k];
      px[k] = x_[i], py[k] = y_[i], pz[k] = z_[i], nx[k] = nx_[i], ny[k] = ny_[i], nz[k] = nz_[i];
    }
  }

 private:
  void allocate(std::size_t capacity, std::vector<float>& storage);
  void put(std::size_t k, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    x_[k] = p[0], y_[k] = p[1], z_[k] = p[2], nx_[k] = n[0], ny_[k] = n[1], nz_[k] = n[2];
  }

  float *x_ = nullptr, *y_ = nullptr, *z_ = nullptr, *nx_ = nullptr, *ny_ = nullptr, *nz_ = nullptr;
  std::size_t n_ = 0;
};

}  // namespace homesight::features
