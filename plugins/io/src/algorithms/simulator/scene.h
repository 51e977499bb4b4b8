#pragma once
// A renderable scene: primitives with materials, the light, windows that let sunlight in, and
// the BVH over it all. Built by the room and object builders, then frozen with finalize().
#include <string>
#include <vector>

#include "bvh.h"
#include "geometry.h"

namespace homesight::io::sim {

// A rectangular opening in a wall. Sunlight reaches a point when the ray from it towards the
// sun passes through one of these (cast shadows of objects are not modelled).
struct Window {
  Vec3 centre;
  Vec3 u, v;                   // unit axes in the wall plane (u horizontal, v up)
  Vec3 normal;                 // unit, pointing into the room
  float hu = 0.5f, hv = 0.5f;  // half sizes, metres
};

struct Lighting {
  Vec3 ambient{0.35f, 0.35f, 0.35f};  // irradiance from everywhere
  Vec3 lamp_position{0, 0, 2.5f};     // a ceiling lamp (point light)
  Vec3 lamp_rgb{1.0f, 1.0f, 1.0f};    // its intensity at 1 m
  float lamp_falloff = 0.15f;         // irradiance = rgb / (1 + falloff * d^2): dim corners
  bool sun = false;
  Vec3 sun_direction{0, 0, -1};  // unit, the direction sunlight travels
  Vec3 sun_rgb{0, 0, 0};
  float exposure_bias = 1.0f;  // multiplies the auto-exposure target (a dim or bright scene)
};

// A part of an object or room, in its owner's frame (metres; z up).
struct Part {
  Shape shape = Shape::Box;
  Vec3 centre = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec3 size{0.1f, 0.1f, 0.1f};  // as Primitive::size
  int material = 0;             // index into the owner's materials
};

class Scene {
 public:
  std::vector<Primitive> prims;
  std::vector<Material> materials;
  std::vector<Window> windows;
  Lighting light;
  Vec3 background{0.03f, 0.03f, 0.035f};  // radiance where a ray hits nothing

  int add_material(const Material& m) {
    materials.push_back(m);
    return static_cast<int>(materials.size()) - 1;
  }
  // Add parts placed by the planar pose (x, y, yaw) on the floor; materials are appended.
  void add_parts(const std::vector<Part>& parts, const std::vector<Material>& mats, double x, double y, double yaw,
                 std::uint16_t instance, std::uint8_t pixel_class);
  void add_primitive(Shape shape, const Vec3& centre, const Mat3& R, const Vec3& size, int material,
                     std::uint16_t instance, std::uint8_t pixel_class);
  // Build the BVH; call after the last primitive.
  void finalize();
  const Bvh& bvh() const { return bvh_; }

 private:
  Bvh bvh_;
};

inline Mat3 rot_z(float a) { return Eigen::AngleAxisf(a, Vec3::UnitZ()).toRotationMatrix(); }
inline Mat3 rot_y(float a) { return Eigen::AngleAxisf(a, Vec3::UnitY()).toRotationMatrix(); }
inline Mat3 rot_x(float a) { return Eigen::AngleAxisf(a, Vec3::UnitX()).toRotationMatrix(); }

}  // namespace homesight::io::sim
