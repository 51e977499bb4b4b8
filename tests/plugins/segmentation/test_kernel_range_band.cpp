// kernels/range_band: the vectorised distance filter and floor band marks equal their scalar
// reference, pixel for pixel, at every length and alignment.
#include <doctest/doctest.h>

#include "algorithms/labels.h"
#include "kernel_fixtures.h"
#include "kernels/range_band.h"

using namespace homesight;
using namespace homesight::seg;

TEST_CASE("range_band_marks equals its scalar reference") {
  const float zmax = 3.f;
  const auto points = segtest::kernel_points(4096 + 37, 11, zmax);
  // A tilted floor through the points, and none (band 0).
  const PlaneF planes[] = {PlaneF{0.f, -0.96f, -0.28f, 1.1f}, PlaneF{}};
  for (const PlaneF& plane : planes)
    for (float band : {0.f, 0.5f, 1.5f})
      for (std::size_t begin : {0, 1, 3})
        for (std::size_t n : {0, 1, 5, 16, 63, 4096}) {
          std::vector<std::uint8_t> m(n + 1, 9), l(n + 1, 9), rm(n + 1, 9), rl(n + 1, 9);
          const RangeCounts c = range_band_marks(points.data() + begin, n, zmax, plane, band, m.data(), l.data());
          const RangeCounts r =
              range_band_marks_reference(points.data() + begin, n, zmax, plane, band, rm.data(), rl.data());
          CHECK(c.in_range == r.in_range);
          CHECK(c.band == r.band);
          CHECK(m == rm);
          CHECK(l == rl);
          CHECK(m[n] == 9);  // nothing written past the run
        }
}

TEST_CASE("range_band_marks: the codes of each kind of point") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<pcl::PointXYZRGBA> p(4);
  p[0].x = p[0].y = p[0].z = nan;      // invalid
  p[1].x = 0, p[1].y = 0, p[1].z = 5;  // too far
  p[2].x = 0, p[2].y = 1, p[2].z = 2;  // in range, on the floor y = 1
  p[3].x = 0, p[3].y = 0, p[3].z = 2;  // in range, 1 m above it
  std::uint8_t m[4], l[4];
  const RangeCounts c = range_band_marks(p.data(), 4, 3.f, PlaneF{0, -1, 0, 1}, 0.1f, m, l);
  CHECK(c.in_range == 2);
  CHECK(c.band == 1);
  CHECK(m[0] == kOut);
  CHECK(m[1] == kOut);
  CHECK(m[2] == kInBand);
  CHECK(m[3] == kInRange);
  CHECK(l[0] == kInvalid);
  CHECK(l[1] == kTooFar);
  CHECK(l[2] == kRejected);
  CHECK(l[3] == kRejected);
}
