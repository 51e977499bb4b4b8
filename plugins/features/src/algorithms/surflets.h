#pragma once
// A segment's surflets (oriented points: position and unit normal) copied together, for SPRH:
// its pairs read them at random, and in place a segment's points lie spread over the frame's
// 10 MB cloud and 5 MB of normals. The positions one array per coordinate (the object size
// sweeps them), and each surflet as one record (the pairs gather them). The same surflets as
// SurfacePoints, in its order.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/segment_view.h"
#include "homesight/kernels/simd.h"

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

  // The surflets `index[0 .. count)` into a batch's arrays. Each surflet is also kept as one
  // record of 8 floats (x, y, z, nx, ny, nz and two unused), 32-byte aligned: a random surflet
  // is then one cache line, not six (a segment's arrays exceed the L1 cache), and four of them
  // are two 4 × 4 transposes into the batch.
  void gather(const std::uint32_t* index, std::size_t count, float* px, float* py, float* pz, float* nx, float* ny,
              float* nz) const {
    using kernels::Float4;
    std::size_t k = 0;
    for (; k + 4 <= count; k += 4) {
      const float *s0 = record(index[k]), *s1 = record(index[k + 1]), *s2 = record(index[k + 2]),
                  *s3 = record(index[k + 3]);
      Float4 x, y, z, n0, n1, n2, unused0, unused1;
      kernels::transpose(kernels::load4(s0), kernels::load4(s1), kernels::load4(s2), kernels::load4(s3), x, y, z, n0);
      kernels::transpose(kernels::load4(s0 + 4), kernels::load4(s1 + 4), kernels::load4(s2 + 4), kernels::load4(s3 + 4),
                         n1, n2, unused0, unused1);
      kernels::store4(px + k, x), kernels::store4(py + k, y), kernels::store4(pz + k, z);
      kernels::store4(nx + k, n0), kernels::store4(ny + k, n1), kernels::store4(nz + k, n2);
    }
    for (; k < count; ++k) {
      const float* r = record(index[k]);
      px[k] = r[0], py[k] = r[1], pz[k] = r[2], nx[k] = r[3], ny[k] = r[4], nz[k] = r[5];
    }
  }

 private:
  static constexpr std::size_t kRecord = 8;  // floats per surflet record
  const float* record(std::uint32_t i) const { return records_ + kRecord * i; }
  void allocate(std::size_t capacity, std::vector<float>& storage);
  void put(std::size_t k, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    x_[k] = p[0], y_[k] = p[1], z_[k] = p[2];
    float* r = records_ + kRecord * k;
    r[0] = p[0], r[1] = p[1], r[2] = p[2], r[3] = n[0], r[4] = n[1], r[5] = n[2], r[6] = 0.0f, r[7] = 0.0f;
  }

  float *x_ = nullptr, *y_ = nullptr, *z_ = nullptr, *records_ = nullptr;
  std::size_t n_ = 0;
};

}  // namespace homesight::features
