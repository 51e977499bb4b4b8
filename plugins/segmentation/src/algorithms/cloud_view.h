#pragma once
// Read-only access to a frame's cloud as the segmentation stages see it: an image of points
// (height 1 when unorganized), a point being valid when its coordinates are finite.
#include <cmath>
#include <cstddef>

#include "homesight/kernels/finite.h"
#include "homesight/types/frame.h"

namespace homesight::seg {

struct CloudView {
  const pcl::PointXYZRGBA* points = nullptr;
  int width = 0, height = 0;
  std::size_t size = 0;
  bool organized = false;
  Intrinsics intrinsics;

  CloudView() = default;
  explicit CloudView(const Frame& f) {
    if (!f.cloud) return;
    points = f.cloud->points.data();
    size = f.cloud->points.size();
    organized = f.cloud->height > 1 && std::size_t(f.cloud->width) * f.cloud->height == size;
    width = organized ? int(f.cloud->width) : int(size);
    height = organized ? int(f.cloud->height) : (size ? 1 : 0);
    intrinsics = f.intrinsics;
  }
  bool valid(std::size_t i) const {
    const auto& p = points[i];
    return kernels::finite3(p.x, p.y, p.z);
  }
};

}  // namespace homesight::seg
