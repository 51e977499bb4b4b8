#pragma once
// Camera poses at a frame's stamp, for ros.bag and the live node alike: from a tf2 buffer
// (the bag's /tf, or a live listener's), or interpolated in odometry times the camera mounting.
#include <tf2/buffer_core.h>

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

namespace homesight::rosio {

using StampedPose = std::pair<double, Eigen::Isometry3d>;  // stamp (s), base-to-world

Eigen::Isometry3d to_isometry(const geometry_msgs::Transform& t);

// Camera-to-world from `camera` to `world` at `stamp`, interpolated by tf2. Returns "" and sets
// `pose`, or returns why not (for a data error).
std::string tf_pose(const tf2::BufferCore& tf, const std::string& world, const std::string& camera,
                    const ros::Time& stamp, Eigen::Isometry3d& pose);

// Odometry sorted by stamp, linearly interpolated (slerp) at `stamp`, times `mounting`; beyond
// either end the nearest within `tolerance`. Returns "" and sets `pose`, or why not.
std::string odometry_pose(const std::vector<StampedPose>& odom, double stamp, const Eigen::Isometry3d& mounting,
                          double tolerance, Eigen::Isometry3d& pose);

}  // namespace homesight::rosio
