#include "geometry.h"

namespace homesight::io::sim {

Box3 world_bounds(const Primitive& p) {
  // Half extents of the local bounding box, rotated: |R| * h bounds the rotated box exactly.
  Vec3 h = p.size;  // boxes and ellipsoids
  if (p.shape == Shape::Cylinder) {
    const float r = std::max(p.size[0], p.size[1]);
    h = Vec3(r, r, p.size[2]);
  }
  const Vec3 e = p.R.cwiseAbs() * h;
  return Box3(p.t - e, p.t + e);
}

float intersect_world(const Primitive& p, const Vec3& origin, const Vec3& dir, float tmin, float tmax) {
  Vec3 o = p.R.transpose() * (origin - p.t);
  Vec3 d = p.R.transpose() * dir;
  if (p.shape == Shape::Ellipsoid) {
    o = o.cwiseQuotient(p.size);
    d = d.cwiseQuotient(p.size);
  }
  return intersect_local(p.shape, p.size, o, d, tmin, tmax);
}

}  // namespace homesight::io::sim
