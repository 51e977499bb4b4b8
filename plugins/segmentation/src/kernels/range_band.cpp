#include "kernels/range_band.h"

#include "algorithms/labels.h"

namespace homesight::seg {

namespace {

// Branch-free, so that it vectorises (four points at a time; simd.h).
HOMESIGHT_KERNEL RangeCounts marks(const pcl::PointXYZRGBA* __restrict P, std::size_t n, float zmax, PlaneF pl, float b,
                                   std::uint8_t* __restrict mark, std::uint8_t* __restrict labels) {
  unsigned n_range = 0, n_band = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = P[i].x, y = P[i].y, z = P[i].z;
    const bool in = in_range(x, y, z, zmax);
    const bool near = in_band(pl, x, y, z, b);
    const bool near_floor = in & near;
    // Per coordinate, not finite3: in_range tests x and y already, so z adds one compare.
    const bool fx = kernels::finite(x), fy = kernels::finite(y), fz = kernels::finite(z);
    mark[i] = std::uint8_t(in + near_floor);  // kOut, kInRange, kInBand
    labels[i] = start_label(fx & fy & fz, in);
    n_range += in, n_band += near_floor;
  }
  static_assert(kOut == 0 && kInRange == 1 && kInBand == 2, "marks() computes the codes");
  return RangeCounts{n_range, n_band};
}

}  // namespace

RangeCounts range_band_marks(const pcl::PointXYZRGBA* points, std::size_t n, float zmax, const PlaneF& calibrated,
                             float band, std::uint8_t* mark, std::uint8_t* labels) {
  return marks(points, n, zmax, calibrated, band, mark, labels);
}

RangeCounts range_band_marks_reference(const pcl::PointXYZRGBA* points, std::size_t n, float zmax,
                                       const PlaneF& calibrated, float band, std::uint8_t* mark, std::uint8_t* labels) {
  RangeCounts c;
  const PlaneF& pl = calibrated;
  for (std::size_t i = 0; i < n; ++i) {
    const pcl::PointXYZRGBA& p = points[i];
    mark[i] = kOut;
    labels[i] = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) ? kTooFar : kInvalid;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !(p.z > 0.f) || !(p.z <= zmax)) continue;
    ++c.in_range;
    mark[i] = kInRange;
    labels[i] = kRejected;
    if (std::fabs(pl.a * p.x + pl.b * p.y + pl.c * p.z + pl.d) < band) mark[i] = kInBand, ++c.band;
  }
  return c;
}

}  // namespace homesight::seg
