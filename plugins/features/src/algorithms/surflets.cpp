#include "algorithms/surflets.h"

#include "algorithms/surface.h"

namespace homesight::features {

void Surflets::allocate(std::size_t capacity, std::vector<float>& storage) {
  if (storage.size() < 6 * capacity) storage.resize(6 * capacity);
  float* p = storage.data();
  x_ = p, y_ = p + capacity, z_ = p + 2 * capacity, nx_ = p + 3 * capacity, ny_ = p + 4 * capacity,
  nz_ = p + 5 * capacity;
}

Surflets::Surflets(const SegmentView& s, double normal_radius, std::vector<float>& storage) {
  if (s.normals) {
    const auto& points = *s.frame.cloud;
    const auto& normals = *s.normals->normals;
    allocate(s.points.size(), storage);
    for (int i : s.points) {
      const pcl::Normal& nn = normals[static_cast<std::size_t>(i)];
      if (!SurfacePoints::usable(nn)) continue;
      put(n_++, points[static_cast<std::size_t>(i)].getVector3fMap(), SurfacePoints::unit_normal(nn));
    }
    return;
  }
  const SurfacePoints sp = surface_points(s, normal_radius);
  allocate(static_cast<std::size_t>(sp.size()), storage);
  for (Eigen::Index k = 0; k < sp.size(); ++k) put(n_++, sp.point(k), sp.normal(k));
}

}  // namespace homesight::features
