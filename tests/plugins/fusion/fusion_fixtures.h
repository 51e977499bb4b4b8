#pragma once
// Builders shared by the fusion tests: score vectors, posed frames, candidates.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "homesight/harness.h"
#include "homesight/types/frame.h"
#include "homesight/types/scores.h"
#include "homesight/types/segment.h"
#include "test_support.h"

namespace homesight::fusiontest {

inline Scores scores(std::vector<std::string> labels, std::vector<float> values) {
  Scores s;
  s.labels = std::move(labels);
  s.values = Eigen::Map<const Eigen::VectorXf>(values.data(), Eigen::Index(values.size()));
  s.confidence = s.values.size() ? s.values.maxCoeff() : 0.f;
  return s;
}

inline std::vector<float> values(const Scores& s) {
  return std::vector<float>(s.values.data(), s.values.data() + s.values.size());
}

// A frame whose camera sits at (x, y, 1 m) in the map, looking along the map's +x axis rotated by
// yaw (optical z forward = map direction yaw, optical x right, optical y down).
inline Frame posed_frame(double x, double y, double yaw = 0.0) {
  Frame f;
  Eigen::Matrix3d r;
  const Eigen::Vector3d fwd(std::cos(yaw), std::sin(yaw), 0), right(std::sin(yaw), -std::cos(yaw), 0), down(0, 0, -1);
  r.col(0) = right, r.col(1) = down, r.col(2) = fwd;
  f.camera_pose = Eigen::Isometry3d::Identity();
  f.camera_pose.linear() = r;
  f.camera_pose.translation() = Eigen::Vector3d(x, y, 1.0);
  f.has_pose = true;
  return f;
}

// A candidate whose centroid is at map point `m` as seen from frame f, with `points` points.
inline Segment candidate_at(const Frame& f, const Eigen::Vector3d& m, std::size_t points) {
  Segment s;
  s.centroid = (f.camera_pose.inverse() * m).cast<float>();
  s.indices.resize(points);
  for (std::size_t i = 0; i < points; ++i) s.indices[i] = int(i);
  return s;
}

inline SampleInfo sample(const std::string& id, const std::string& sequence = "run", int view = 0) {
  SampleInfo s;
  s.id = id;
  s.sequence = sequence;
  s.view = view;
  return s;
}

}  // namespace homesight::fusiontest
