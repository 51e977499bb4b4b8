#pragma once
// The per-frame pass of wall removal's wall test (is_wall, algorithms/wall_removal.h; thesis
// §4.3.3, Algorithm 2): the measured points seen beyond a candidate wall — the rule for one
// point, the strided count over the frame (branch-free) and the plain scalar loop it is tested
// against (tests/plugins/segmentation/test_kernel_behind_plane.cpp).
#include <cstddef>

#include "kernels/range_band.h"

namespace homesight::seg {

// `plane` flipped so that the camera (the origin) is on its positive side: d ≥ 0.
inline PlaneF facing_camera(const PlaneF& plane) {
  const float sign = plane.d >= 0.0f ? 1.0f : -1.0f;
  return PlaneF{sign * plane.a, sign * plane.b, sign * plane.c, sign * plane.d};
}

// A point more than `margin` beyond `facing` (facing_camera's): its height below −margin. NaN
// compares false, so unmeasured pixels are never behind.
inline bool is_behind(const PlaneF& facing, float x, float y, float z, float margin) {
  return facing.height(x, y, z) < -margin;
}

// Of points 0, stride, 2·stride, ... below n (stride ≥ 1), those behind `facing`.
std::size_t count_behind(const pcl::PointXYZRGBA* points, std::size_t n, std::size_t stride, const PlaneF& facing,
                         float margin);
// The same, one branch at a time: the reference the kernel must equal.
std::size_t count_behind_reference(const pcl::PointXYZRGBA* points, std::size_t n, std::size_t stride,
                                   const PlaneF& facing, float margin);

}  // namespace homesight::seg
