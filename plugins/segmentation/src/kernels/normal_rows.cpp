#include "kernels/normal_rows.h"

#include <cmath>
#include <cstring>

#include "homesight/kernels/finite.h"

namespace homesight::seg {

using kernels::finite;
using kernels::Float4;
using kernels::Int4;
using kernels::select;
using kernels::transpose;

namespace {

// Four points at a time, transposed into one vector per coordinate, the mask's bytes widened to
// lanes; the scalar selects, lane by lane.
template <bool kMask>
HOMESIGHT_KERNEL void gather_points(std::size_t n, const pcl::PointXYZRGBA* points, const std::uint8_t* usable,
                                    float* __restrict gx, float* __restrict gy, float* __restrict gz,
                                    float* __restrict gu) {
  const Float4 zero = {0.f, 0.f, 0.f, 0.f}, one = {1.f, 1.f, 1.f, 1.f};
  std::size_t u = 0;
  for (; u + 4 <= n; u += 4) {
    Float4 p[4];
    for (int j = 0; j < 4; ++j) std::memcpy(&p[j], &points[u + std::size_t(j)].x, sizeof(Float4));
    Float4 x, y, z, w;
    transpose(p[0], p[1], p[2], p[3], x, y, z, w);
    Int4 ok = finite(x) & finite(y) & finite(z);
    if (kMask) {
      const Int4 bytes = {usable[u], usable[u + 1], usable[u + 2], usable[u + 3]};
      ok &= bytes != Int4{0, 0, 0, 0};
    }
    const Float4 ox = select(ok, x, zero), oy = select(ok, y, zero), oz = select(ok, z, zero),
                 ou = select(ok, one, zero);
    std::memcpy(gx + u, &ox, sizeof ox), std::memcpy(gy + u, &oy, sizeof oy), std::memcpy(gz + u, &oz, sizeof oz);
    std::memcpy(gu + u, &ou, sizeof ou);
  }
  for (; u < n; ++u) {
    const float x = points[u].x, y = points[u].y, z = points[u].z;
    const bool use = !kMask || usable[u] != 0, fin = kernels::finite3(x, y, z);
    const bool ok = use & fin;
    gx[u] = ok ? x : 0.f, gy[u] = ok ? y : 0.f, gz[u] = ok ? z : 0.f;
    gu[u] = ok ? 1.f : 0.f;
  }
}

// Masks are 0/1 factors, so the loop vectorises (HOMESIGHT_KERNEL, simd.h).
HOMESIGHT_KERNEL void differences(std::size_t W, float edge, float vertical_mask, const float* __restrict cx,
                                  const float* __restrict cy, const float* __restrict cz, const float* __restrict cu,
                                  const float* __restrict ax, const float* __restrict ay, const float* __restrict az,
                                  const float* __restrict au, const float* __restrict bx, const float* __restrict by,
                                  const float* __restrict bz, const float* __restrict bu, float* __restrict o) {
  for (std::size_t u = 0; u < W; ++u) {
    const float zl = cz[u], zr = cz[u + 2], za = az[u + 1], zb = bz[u + 1];
    // The padding's usable factor is 0: no horizontal difference at the image's sides.
    const float mh = cu[u] * cu[u + 2] * float(std::fabs(zl - zr) <= edge * (std::fabs(zl) + 1.f) * 2.f);
    const float mv =
        vertical_mask * au[u + 1] * bu[u + 1] * float(std::fabs(za - zb) <= edge * (std::fabs(za) + 1.f) * 2.f);
    float* d = o + 8 * u;
    d[0] = (cx[u + 2] - cx[u]) * mh, d[1] = (cy[u + 2] - cy[u]) * mh, d[2] = (zr - zl) * mh, d[3] = mh;
    d[4] = (bx[u + 1] - ax[u + 1]) * mv, d[5] = (by[u + 1] - ay[u + 1]) * mv, d[6] = (zb - za) * mv, d[7] = mv;
  }
}

}  // namespace

void gather_row(std::size_t n, const pcl::PointXYZRGBA* points, const std::uint8_t* usable, float* gx, float* gy,
                float* gz, float* gu) {
  if (usable)
    gather_points<true>(n, points, usable, gx, gy, gz, gu);
  else
    gather_points<false>(n, points, nullptr, gx, gy, gz, gu);
}

void gather_row_reference(std::size_t n, const pcl::PointXYZRGBA* points, const std::uint8_t* usable, float* gx,
                          float* gy, float* gz, float* gu) {
  for (std::size_t u = 0; u < n; ++u) {
    const pcl::PointXYZRGBA& p = points[u];
    gx[u] = gy[u] = gz[u] = gu[u] = 0.f;
    if (usable && !usable[u]) continue;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    gx[u] = p.x, gy[u] = p.y, gz[u] = p.z, gu[u] = 1.f;
  }
}

void masked_differences(std::size_t W, float edge, float vertical_mask, const GatheredRows& r, float* o) {
  differences(W, edge, vertical_mask, r.cx, r.cy, r.cz, r.cu, r.ax, r.ay, r.az, r.au, r.bx, r.by, r.bz, r.bu, o);
}

void masked_differences_reference(std::size_t W, float edge, float vertical_mask, const GatheredRows& r, float* o) {
  for (std::size_t u = 0; u < W; ++u) {
    float* d = o + 8 * u;
    for (int k = 0; k < 8; ++k) d[k] = 0.f;
    const std::size_t left = u, right = u + 2, mid = u + 1;
    if (r.cu[left] != 0.f && r.cu[right] != 0.f &&
        std::fabs(r.cz[left] - r.cz[right]) <= edge * (std::fabs(r.cz[left]) + 1.f) * 2.f) {
      d[0] = r.cx[right] - r.cx[left], d[1] = r.cy[right] - r.cy[left], d[2] = r.cz[right] - r.cz[left], d[3] = 1.f;
    }
    if (vertical_mask != 0.f && r.au[mid] != 0.f && r.bu[mid] != 0.f &&
        std::fabs(r.az[mid] - r.bz[mid]) <= edge * (std::fabs(r.az[mid]) + 1.f) * 2.f) {
      d[4] = r.bx[mid] - r.ax[mid], d[5] = r.by[mid] - r.ay[mid], d[6] = r.bz[mid] - r.az[mid], d[7] = 1.f;
    }
  }
}

}  // namespace homesight::seg
