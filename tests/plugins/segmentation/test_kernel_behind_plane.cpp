// kernels/behind_plane: wall removal's count of the points seen beyond a candidate wall equals
// its scalar reference, over random frames with holes, every stride, and points on the plane.
#include <doctest/doctest.h>

#include <limits>
#include <vector>

#include "kernel_fixtures.h"
#include "kernels/behind_plane.h"

using namespace homesight;
using namespace homesight::seg;

TEST_CASE("count_behind equals its scalar reference") {
  const auto points = segtest::kernel_points(5000, 41, 4.f);
  const PlaneF planes[] = {
      {0.f, 0.f, -1.f, 2.f}, {0.f, 0.f, 1.f, -2.f}, {0.8f, 0.f, -0.6f, 1.5f}, {0.f, -1.f, 0.f, 0.f}};
  for (const PlaneF& plane : planes)
    for (float margin : {0.f, 0.1f, 10.f})
      for (std::size_t stride : {1, 2, 7, 250})
        for (std::size_t n : {0, 1, 2, 999, 5000}) {
          CAPTURE(margin);
          CAPTURE(stride);
          CAPTURE(n);
          const PlaneF facing = facing_camera(plane);
          CHECK(count_behind(points.data(), n, stride, facing, margin) ==
                count_behind_reference(points.data(), n, stride, facing, margin));
        }
}

TEST_CASE("behind a wall: nothing on it, nothing unmeasured, everything beyond the margin") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const PlaneF wall = facing_camera(PlaneF{0.f, 0.f, 1.f, -2.f});  // z = 2, the camera at z = 0
  CHECK(wall.d > 0.f);
  std::vector<pcl::PointXYZRGBA> points(10);
  for (std::size_t k = 0; k < points.size(); ++k) points[k].x = float(k), points[k].y = 0.f, points[k].z = 2.f;
  CHECK(count_behind(points.data(), points.size(), 1, wall, 0.f) == 0);  // all on the plane
  for (auto& p : points) p.z = 2.5f;
  CHECK(count_behind(points.data(), points.size(), 1, wall, 0.1f) == 10);
  CHECK(count_behind(points.data(), points.size(), 3, wall, 0.1f) == 4);  // 0, 3, 6, 9
  CHECK(count_behind(points.data(), points.size(), 1, wall, 1.f) == 0);
  points[4].z = nan, points[5].x = nan;
  CHECK(count_behind(points.data(), points.size(), 1, wall, 0.1f) == 8);
  CHECK(count_behind_reference(points.data(), points.size(), 1, wall, 0.1f) == 8);
}
