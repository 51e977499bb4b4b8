#include "kernels/plane_inliers.h"

#include <cstdint>

namespace homesight::seg {

namespace {

HOMESIGHT_KERNEL std::size_t count(const float* __restrict X, const float* __restrict Y, const float* __restrict Z,
                                   std::size_t n, PlaneF pl, float thr) {
  std::uint32_t c = 0;  // 32 bits: the loop vectorises 4 points wide
  for (std::size_t k = 0; k < n; ++k) c += is_inlier(pl, X[k], Y[k], Z[k], thr);
  return c;
}

// Every point is written to both sides and kept on the one it belongs to: no branch per point
// (walls and objects interleave). Without coordinates for the inliers when `in_xyz` is false.
template <bool in_xyz>
std::size_t split(const int* index, const float* X, const float* Y, const float* Z, std::size_t n, PlaneF pl, float thr,
                  const PointArrays& in, const PointArrays& out) {
  std::size_t na = 0, nb = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const float x = X[k], y = Y[k], z = Z[k];
    const bool t = is_inlier(pl, x, y, z, thr);
    in.index[na] = index[k];
    if constexpr (in_xyz) in.x[na] = x, in.y[na] = y, in.z[na] = z;
    out.index[nb] = index[k], out.x[nb] = x, out.y[nb] = y, out.z[nb] = z;
    na += t, nb += !t;
  }
  return na;
}

}  // namespace

std::size_t count_inliers(const float* x, const float* y, const float* z, std::size_t n, const PlaneF& pl,
                          float threshold) {
  return count(x, y, z, n, pl, threshold);
}

std::size_t count_inliers_reference(const float* x, const float* y, const float* z, std::size_t n, const PlaneF& pl,
                                    float threshold) {
  std::size_t c = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const float d = pl.a * x[k] + pl.b * y[k] + pl.c * z[k] + pl.d;
    if (std::fabs(d) <= threshold) ++c;
  }
  return c;
}

void add_inliers_reference(const float* x, const float* y, const float* z, std::size_t n, const PlaneF& pl,
                           float threshold, PlaneAccumulator& sums) {
  for (std::size_t k = 0; k < n; ++k) {
    const float d = pl.a * x[k] + pl.b * y[k] + pl.c * z[k] + pl.d;
    if (std::fabs(d) <= threshold) sums.add(x[k], y[k], z[k]);
  }
}

std::size_t split_inliers(const int* index, const float* x, const float* y, const float* z, std::size_t n,
                          const PlaneF& pl, float threshold, const PointArrays& in, const PointArrays& out) {
  return in.x ? split<true>(index, x, y, z, n, pl, threshold, in, out)
              : split<false>(index, x, y, z, n, pl, threshold, in, out);
}

std::size_t split_inliers_reference(const int* index, const float* x, const float* y, const float* z, std::size_t n,
                                    const PlaneF& pl, float threshold, const PointArrays& in, const PointArrays& out) {
  std::size_t na = 0, nb = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const float d = pl.a * x[k] + pl.b * y[k] + pl.c * z[k] + pl.d;
    if (std::fabs(d) <= threshold) {
      in.index[na] = index[k];
      if (in.x) in.x[na] = x[k], in.y[na] = y[k], in.z[na] = z[k];
      ++na;
    } else {
      out.index[nb] = index[k], out.x[nb] = x[k], out.y[nb] = y[k], out.z[nb] = z[k];
      ++nb;
    }
  }
  return na;
}

}  // namespace homesight::seg
