#pragma once
// The simulator's scene vocabulary: analytic primitives (boxes and slabs, capped cylinders and
// cones, ellipsoids) with materials, and their exact ray intersections in the primitive's frame.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace homesight::io::sim {

using Vec3 = Eigen::Vector3f;
using Mat3 = Eigen::Matrix3f;
using Box3 = Eigen::AlignedBox3f;

enum class Shape : std::uint8_t {
  Box,       // size = half extents (slabs and legs are thin boxes)
  Cylinder,  // axis = local z; size = (bottom radius, top radius, half height): cones too
  Ellipsoid  // size = radii
};

enum class Texture : std::uint8_t {
  Uniform,  // albedo
  Stripes,  // albedo / albedo2 bands of width `scale` along `axis`
  Checker,  // 3-D checker of cell `scale`
  Noise,    // albedo..albedo2 mixed by smooth noise of feature size `scale`
  Panel,    // albedo, with a printed panel (albedo2 with text lines) inside [panel_lo, panel_hi]
  Wood,     // planks `scale` wide along x, grain and per-plank tint (floors)
  Tiles,    // square tiles of side `scale`, albedo2 grout
  Carpet    // fine fibre noise
};

struct Material {
  Vec3 albedo{0.5f, 0.5f, 0.5f};   // linear RGB reflectance, 0..1
  Vec3 albedo2{0.2f, 0.2f, 0.2f};  // second colour of the texture
  Texture texture = Texture::Uniform;
  float scale = 0.1f;  // metres
  int axis = 2;
  Vec3 panel_lo{0, 0, 0}, panel_hi{0, 0, 0};  // Panel: region in the primitive's local frame
  float specular = 0.0f;                      // 0 matte .. 1 mirror-like (glossy plastic ~0.3, metal ~0.7)
  float shininess = 32.0f;                    // Blinn-Phong exponent
  float ir_albedo = -1.0f;                    // reflectance at the Kinect's 830 nm; < 0 = luminance of albedo
  Vec3 emission{0, 0, 0};                     // light sources seen by the camera (the sky through a window)
  bool no_depth = false;                      // glass, sky: the Kinect never measures these
};

// A primitive placed in the scene: local frame (R, t) is local-to-world.
struct Primitive {
  Shape shape = Shape::Box;
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 size{0.5f, 0.5f, 0.5f};
  std::uint16_t material = 0;
  std::uint16_t instance = 0;    // 0 = background, else object id + 1
  std::uint8_t pixel_class = 0;  // PixelClass code: 1 floor, 2 wall, 3 object, 4 other
};

// World-space bounding box of a primitive.
Box3 world_bounds(const Primitive& p);

// A ray in a primitive's local frame, for a shape that was pre-transformed: ellipsoids are
// intersected in unit-sphere coordinates (origin and direction already divided by the radii).
// Returns the ray parameter of the first hit in (tmin, tmax), or a negative number.
// Inline: it is the renderer's innermost loop.
inline float intersect_local(Shape shape, const Vec3& size, const Vec3& o, const Vec3& d, float tmin, float tmax);

// Outward unit normal at a local surface point (real local coordinates, not unit-sphere ones).
// Inline: the renderer asks it once a pixel.
inline Vec3 local_normal(Shape shape, const Vec3& size, const Vec3& p);

// Intersect a world-space ray with one primitive (slower general path, for tests and picking).
float intersect_world(const Primitive& p, const Vec3& origin, const Vec3& dir, float tmin, float tmax);

// ---- inline definitions

// Slab test (Kay & Kajiya 1986).
inline float intersect_box(const Vec3& h, const Vec3& o, const Vec3& d, float tmin, float tmax) {
  float t0 = tmin, t1 = tmax;
  for (int i = 0; i < 3; ++i) {
    const float inv = 1.0f / d[i];
    float a = (-h[i] - o[i]) * inv, b = (h[i] - o[i]) * inv;
    if (a > b) std::swap(a, b);
    if (a > t0) t0 = a;
    if (b < t1) t1 = b;
    if (t0 > t1) return -1.0f;
  }
  // The camera is never inside a primitive, so t0 == tmin means "behind or inside": no hit.
  return t0 > tmin ? t0 : -1.0f;
}

// Capped cone frustum around local z: x^2 + y^2 = (rm + k z)^2 for |z| <= hz.
inline float intersect_cylinder(const Vec3& s, const Vec3& o, const Vec3& d, float tmin, float tmax) {
  const float r0 = s[0], r1 = s[1], hz = s[2];
  const float k = (r1 - r0) / (2.0f * hz), rm = 0.5f * (r0 + r1);
  float best = tmax;
  bool hit = false;
  // Side.
  const float ro = rm + k * o[2];
  const float a = d[0] * d[0] + d[1] * d[1] - k * k * d[2] * d[2];
  const float b = 2.0f * (o[0] * d[0] + o[1] * d[1] - ro * k * d[2]);
  const float c = o[0] * o[0] + o[1] * o[1] - ro * ro;
  if (std::abs(a) > 1e-12f) {
    const float disc = b * b - 4.0f * a * c;
    if (disc >= 0.0f) {
      const float sq = std::sqrt(disc), inv = 0.5f / a;
      float ta = (-b - sq) * inv, tb = (-b + sq) * inv;
      if (ta > tb) std::swap(ta, tb);
      for (float tt : {ta, tb}) {
        if (tt <= tmin || tt >= best) continue;
        const float z = o[2] + tt * d[2];
        if (z < -hz || z > hz || rm + k * z < 0.0f) continue;
        best = tt;
        hit = true;
        break;
      }
    }
  }
  // Caps.
  if (std::abs(d[2]) > 1e-12f) {
    for (int side = 0; side < 2; ++side) {
      const float zc = side ? hz : -hz, rc = side ? r1 : r0;
      const float tt = (zc - o[2]) / d[2];
      if (tt <= tmin || tt >= best) continue;
      const float x = o[0] + tt * d[0], y = o[1] + tt * d[1];
      if (x * x + y * y <= rc * rc) {
        best = tt;
        hit = true;
      }
    }
  }
  return hit ? best : -1.0f;
}

// Unit sphere at the origin (ellipsoids arrive pre-scaled).
inline float intersect_unit_sphere(const Vec3& o, const Vec3& d, float tmin, float tmax) {
  const float a = d.squaredNorm(), b = o.dot(d), c = o.squaredNorm() - 1.0f;
  const float disc = b * b - a * c;
  if (disc < 0.0f) return -1.0f;
  const float sq = std::sqrt(disc);
  float tt = (-b - sq) / a;
  if (tt <= tmin) tt = (-b + sq) / a;
  return (tt > tmin && tt < tmax) ? tt : -1.0f;
}

inline float intersect_local(Shape shape, const Vec3& size, const Vec3& o, const Vec3& d, float tmin, float tmax) {
  switch (shape) {
    case Shape::Box:
      return intersect_box(size, o, d, tmin, tmax);
    case Shape::Cylinder:
      return intersect_cylinder(size, o, d, tmin, tmax);
    case Shape::Ellipsoid:
      return intersect_unit_sphere(o, d, tmin, tmax);
  }
  return -1.0f;
}

inline Vec3 local_normal(Shape shape, const Vec3& s, const Vec3& p) {
  switch (shape) {
    case Shape::Box: {
      // The face whose plane the point is closest to.
      int axis = 0;
      float best = 1e30f;
      for (int i = 0; i < 3; ++i) {
        const float gap = s[i] - std::abs(p[i]);
        if (gap < best) best = gap, axis = i;
      }
      Vec3 n = Vec3::Zero();
      n[axis] = p[axis] >= 0.0f ? 1.0f : -1.0f;
      return n;
    }
    case Shape::Cylinder: {
      const float r0 = s[0], r1 = s[1], hz = s[2];
      const float k = (r1 - r0) / (2.0f * hz);
      const float r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
      const float rz = 0.5f * (r0 + r1) + k * p[2];
      const float cap_gap = hz - std::abs(p[2]);
      if (cap_gap < 1e-4f * (1.0f + hz) || r < rz - 1e-3f) return Vec3(0, 0, p[2] >= 0.0f ? 1.0f : -1.0f);
      if (r < 1e-9f) return Vec3(1, 0, 0);
      // Side of a cone: radial direction tilted by the slope.
      return Vec3(p[0] / r, p[1] / r, -k).normalized();
    }
    case Shape::Ellipsoid:
      return Vec3(p[0] / (s[0] * s[0]), p[1] / (s[1] * s[1]), p[2] / (s[2] * s[2])).normalized();
  }
  return Vec3(0, 0, 1);
}

}  // namespace homesight::io::sim
