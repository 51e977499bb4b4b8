#include "algorithms/bag/poses.h"

#include <tf2/exceptions.h>

#include <algorithm>
#include <cmath>

#include "algorithms/formats/poses.h"

namespace homesight::rosio {

Eigen::Isometry3d to_isometry(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  p.linear() = q.normalized().toRotationMatrix();
  return p;
}

std::string tf_pose(const tf2::BufferCore& tf, const std::string& world, const std::string& camera,
                    const ros::Time& stamp, Eigen::Isometry3d& pose) {
  try {
    // Camera-to-world: maps points in the camera frame into the world frame.
    pose = to_isometry(tf.lookupTransform(world, camera, stamp).transform);
    return "";
  } catch (const tf2::TransformException& e) {
    return "no transform from " + (camera.empty() ? std::string("''") : camera) + " to " + world + ": " + e.what();
  }
}

std::string odometry_pose(const std::vector<StampedPose>& odom, double stamp, const Eigen::Isometry3d& mounting,
                          double tolerance, Eigen::Isometry3d& pose) {
  if (odom.empty()) return "no odometry messages";
  auto hi =
      std::lower_bound(odom.begin(), odom.end(), stamp, [](const StampedPose& a, double t) { return a.first < t; });
  if (hi != odom.end() && hi->first == stamp) {
    pose = hi->second * mounting;
  } else if (hi != odom.begin() && hi != odom.end()) {
    const auto lo = hi - 1;
    const double f = (stamp - lo->first) / (hi->first - lo->first);
    pose = io::poses::interpolate(lo->second, hi->second, f) * mounting;
  } else {
    const auto& near = hi == odom.end() ? odom.back() : odom.front();
    if (std::abs(near.first - stamp) > tolerance)
      return "no odometry around this stamp (odometry spans " + std::to_string(odom.front().first) + " to " +
             std::to_string(odom.back().first) + " s)";
    pose = near.second * mounting;
  }
  return "";
}

}  // namespace homesight::rosio
