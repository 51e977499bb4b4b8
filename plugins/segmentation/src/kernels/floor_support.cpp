#include "kernels/floor_support.h"

#include <algorithm>

namespace homesight::seg {

void add_floor_support(const pcl::PointXYZRGBA* P, const BandNormals& band, const Eigen::Vector3f& nf, float min_dot,
                       PlaneAccumulator& support) {
  PlaneAccumulator a = support;  // a local copy the compiler keeps in registers
  for (std::size_t k = 0; k < band.n; ++k) {
    const pcl::PointXYZRGBA& p = P[band.index[k]];
    const bool ok = band.ok[k] != 0, agrees = floor_like(band.nx[k], band.ny[k], band.nz[k], nf, min_dot);
    a.add_if(ok & agrees, p.x, p.y, p.z);
  }
  support = a;
}

void add_floor_support_reference(const pcl::PointXYZRGBA* P, const BandNormals& band, const Eigen::Vector3f& nf,
                                 float min_dot, PlaneAccumulator& support) {
  for (std::size_t k = 0; k < band.n; ++k) {
    if (!band.ok[k]) continue;
    const float dot = band.nx[k] * nf[0] + band.ny[k] * nf[1] + band.nz[k] * nf[2];
    if (!(dot > min_dot)) continue;
    const pcl::PointXYZRGBA& p = P[band.index[k]];
    support.add(p.x, p.y, p.z);
  }
}

FloorPlane floor_from_support(const PlaneAccumulator& support, std::size_t band_points,
                              const PlaneCoefficients& calibrated, const FloorSettings& s) {
  const std::size_t min_points = std::size_t(std::max<long long>(0, s.min_points));
  if (band_points <= min_points) return FloorPlane{calibrated, false, 0};
  FloorPlane out{calibrated, false, support.count()};
  PlaneCoefficients pca;
  if (support.count() > min_points && support.plane(pca)) {
    out.plane = orient_like(pca, calibrated.head<3>());
    out.refined = true;
  }
  return out;
}

}  // namespace homesight::seg
