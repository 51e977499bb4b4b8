#include "scene.h"

namespace homesight::io::sim {

void Scene::add_primitive(Shape shape, const Vec3& centre, const Mat3& R, const Vec3& size, int material,
                          std::uint16_t instance, std::uint8_t pixel_class) {
  Primitive p;
  p.shape = shape;
  p.t = centre;
  p.R = R;
  p.size = size;
  p.material = static_cast<std::uint16_t>(material);
  p.instance = instance;
  p.pixel_class = pixel_class;
  prims.push_back(p);
}

void Scene::add_parts(const std::vector<Part>& parts, const std::vector<Material>& mats, double x, double y, double yaw,
                      std::uint16_t instance, std::uint8_t pixel_class) {
  const int base = static_cast<int>(materials.size());
  materials.insert(materials.end(), mats.begin(), mats.end());
  const Mat3 R = rot_z(static_cast<float>(yaw));
  const Vec3 t(static_cast<float>(x), static_cast<float>(y), 0.0f);
  for (const Part& part : parts)
    add_primitive(part.shape, R * part.centre + t, R * part.R, part.size, base + part.material, instance, pixel_class);
}

void Scene::finalize() {
  std::vector<Box3> bounds;
  bounds.reserve(prims.size());
  for (const auto& p : prims) bounds.push_back(world_bounds(p));
  bvh_.build(bounds);
}

}  // namespace homesight::io::sim
