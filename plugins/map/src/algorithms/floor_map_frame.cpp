#include "floor_map_frame.h"

#include <cmath>

namespace homesight::fusion {

std::optional<Eigen::Isometry3d> floor_map_from(const Eigen::Vector4d& floor,
                                                const Eigen::Isometry3d& camera_to_world) {
  Eigen::Vector3d n = floor.head<3>();
  double d = floor[3];
  const double len = n.norm();
  if (!(len > 1e-9) || !std::isfinite(d)) return std::nullopt;
  n /= len;
  d /= len;
  // n·p + d = 0 on the floor; the camera (the origin) is above it when d > 0.
  if (d < 0) {
    n = -n;
    d = -d;
  }
  const Eigen::Matrix3d& r = camera_to_world.linear();
  const Eigen::Vector3d up = r * n;
  const Eigen::Vector3d foot = camera_to_world * (-d * n);  // the floor point below the camera
  Eigen::Vector3d forward = r * Eigen::Vector3d::UnitZ();
  forward -= forward.dot(up) * up;
  if (forward.norm() < 1e-6) {  // looking straight down: take the camera's x axis
    forward = r * Eigen::Vector3d::UnitX();
    forward -= forward.dot(up) * up;
  }
  forward.normalize();
  Eigen::Matrix3d map_axes;  // columns: the map's x, y, z in world coordinates
  map_axes.col(0) = forward;
  map_axes.col(1) = up.cross(forward);
  map_axes.col(2) = up;
  Eigen::Isometry3d world_to_map = Eigen::Isometry3d::Identity();
  world_to_map.linear() = map_axes.transpose();
  world_to_map.translation() = -(map_axes.transpose() * foot);
  return world_to_map;
}

}  // namespace homesight::fusion
