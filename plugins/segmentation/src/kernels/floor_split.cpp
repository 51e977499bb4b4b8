#include "kernels/floor_split.h"

#include "algorithms/labels.h"

namespace homesight::seg {

namespace {

// Branch-free, so that it vectorises (simd.h).
HOMESIGHT_KERNEL SplitCounts split(const pcl::PointXYZRGBA* __restrict Q, const std::uint8_t* __restrict mk,
                                   std::size_t m, PlaneF pl, float margin, float top, std::uint8_t* __restrict lb,
                                   std::uint8_t* __restrict rest) {
  unsigned on_floor = 0, high = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const float h = pl.height(Q[i].x, Q[i].y, Q[i].z);
    const bool in = mk[i] != kOut;
    const bool low = is_floor(h, margin), above = is_high(h, margin, top);
    const bool f = in & low, hi = in & above;
    lb[i] = f ? std::uint8_t(kFloor) : lb[i];
    rest[i] = in & !f & !hi;
    on_floor += f, high += hi;
  }
  return SplitCounts{on_floor, high};
}

}  // namespace

SplitCounts floor_split_marks(const pcl::PointXYZRGBA* points, const std::uint8_t* mark, std::size_t n,
                              const PlaneF& floor, float margin, float top, std::uint8_t* labels, std::uint8_t* rest) {
  return split(points, mark, n, floor, margin, top, labels, rest);
}

SplitCounts floor_split_marks_reference(const pcl::PointXYZRGBA* points, const std::uint8_t* mark, std::size_t n,
                                        const PlaneF& floor, float margin, float top, std::uint8_t* labels,
                                        std::uint8_t* rest) {
  SplitCounts c;
  for (std::size_t i = 0; i < n; ++i) {
    rest[i] = 0;
    if (mark[i] == kOut) continue;
    const pcl::PointXYZRGBA& p = points[i];
    const float h = floor.a * p.x + floor.b * p.y + floor.c * p.z + floor.d;
    if (h <= margin) {
      labels[i] = kFloor;
      ++c.floor;
    } else if (h > top) {
      ++c.high;
    } else {
      rest[i] = 1;
    }
  }
  return c;
}

}  // namespace homesight::seg
