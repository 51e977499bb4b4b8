#include "algorithms/surflets.h"

#include <cstdint>

#include "algorithms/surface.h"

namespace homesight::features {

void Surflets::allocate(std::size_t capacity, std::vector<float>& storage) {
  // Three coordinate arrays, then the records from a 64-byte boundary (a record never straddles
  // two cache lines).
  constexpr std::size_t kAlign = 64 / sizeof(float);
  const std::size_t size = 3 * capacity + kAlign + kRecord * capacity;
  if (storage.size() < size) storage.resize(size);
  float* p = storage.data();
  x_ = p, y_ = p + capacity, z_ = p + 2 * capacity;
  const auto after = reinterpret_cast<std::uintptr_t>(p + 3 * capacity);
  records_ = reinterpret_cast<float*>((after + 63) & ~std::uintptr_t(63));
}

Surflets::Surflets(const SegmentView& s, double normal_radius, std::vector<float>& storage) {
  if (s.normals) {
    const auto& points = *s.frame.cloud;
    const auto& normals = *s.normals->normals;
    allocate(s.points.size(), storage);
    // The normals and points are asked for a few points ahead, as FeatureNode::view does: a
    // segment's rows lie apart in the frame, which the hardware prefetcher does not follow.
    const int* idx = s.points.data();
    const std::size_t count = s.points.size();
    constexpr std::size_t kAhead = 16;
    for (std::size_t k = 0; k < count; ++k) {
      if (k + kAhead < count) {
        __builtin_prefetch(&normals[static_cast<std::size_t>(idx[k + kAhead])]);
        __builtin_prefetch(&points[static_cast<std::size_t>(idx[k + kAhead])]);
      }
      const int i = idx[k];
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
