#pragma once
// A map frame standing on the floor: z along the floor normal (up), z = 0 on the floor, x along
// the first camera's view direction, origin below that camera. The multi-view nodes associate
// candidates on the floor (x, y) and the semantic map draws it from above, so sequences whose
// poses live in an arbitrary world frame (SLAM output, slambook's joinMap) need this frame.
#include <optional>

#include <Eigen/Geometry>

namespace homesight::fusion {

// `floor` (a, b, c, d) in the camera frame, `camera_to_world` the camera's pose. The normal is
// turned towards the camera. Returns world-to-map, or nothing for a degenerate plane.
std::optional<Eigen::Isometry3d> floor_map_from(const Eigen::Vector4d& floor, const Eigen::Isometry3d& camera_to_world);

}  // namespace homesight::fusion
