#include "kernels/behind_plane.h"

#include <cmath>
#include <cstdint>

namespace homesight::seg {

std::size_t count_behind(const pcl::PointXYZRGBA* points, std::size_t n, std::size_t stride, const PlaneF& facing,
                         float margin) {
  std::size_t behind = 0;
  for (std::size_t i = 0; i < n; i += stride) {
    const pcl::PointXYZRGBA& p = points[i];
    behind += is_behind(facing, p.x, p.y, p.z, margin);
  }
  return behind;
}

std::size_t count_behind_reference(const pcl::PointXYZRGBA* points, std::size_t n, std::size_t stride,
                                   const PlaneF& facing, float margin) {
  std::size_t behind = 0;
  for (std::size_t i = 0; i < n; i += stride) {
    const pcl::PointXYZRGBA& p = points[i];
    if (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z)) continue;
    const float h = facing.a * p.x + facing.b * p.y + facing.c * p.z + facing.d;
    if (h < -margin) ++behind;
  }
  return behind;
}

}  // namespace homesight::seg
