#pragma once
// Camera pose text formats: `tx ty tz qx qy qz qw` lines (slambook, TUM, io.pcd pose files) and
// 4x4 matrix files (7-Scenes). All are camera-to-world, which is what Frame::camera_pose holds.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace homesight::io::poses {

// A pose read from a text line, or why it could not be (the message names file and line).
struct Parsed {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string error;  // empty = ok
  bool ok() const { return error.empty(); }
};

// Parses the seven numbers tx ty tz qx qy qz qw from `tok[first..first+7)`; the quaternion is
// normalised (a zero or non-finite quaternion is an error). `where` is "file:line".
Parsed from_tq(const std::vector<std::string>& tok, std::size_t first, const std::string& where);

// Reads a 4x4 row-major matrix file (16 numbers over 4 lines); the last row must be 0 0 0 1 and
// the rotation orthonormal within 1e-3. Errors name the file and line.
Parsed from_matrix_file(const std::string& path);

// One pose per line (slambook pose.txt): blank and '#' lines are skipped. Entry k is the k-th pose
// line; bad lines are kept as entries with an error, so only the frame they belong to fails.
std::vector<Parsed> read_tq_lines(const std::string& path);

// Interpolates between two poses (linear in translation, slerp in rotation), t in [0,1].
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t);

}  // namespace homesight::io::poses
