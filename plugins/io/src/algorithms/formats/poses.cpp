#include "algorithms/formats/poses.h"

#include <cmath>

#include "algorithms/formats/files.h"
#include "homesight/error.h"

namespace homesight::io::poses {

Parsed from_tq(const std::vector<std::string>& tok, std::size_t first, const std::string& where) {
  Parsed p;
  if (tok.size() != first + 7) {
    p.error = where + ": expected 7 numbers 'tx ty tz qx qy qz qw', found " +
              std::to_string(tok.size() - std::min(tok.size(), first));
    return p;
  }
  double v[7];
  for (int i = 0; i < 7; ++i) {
    if (!files::parse_double(tok[first + i], v[i]) || !std::isfinite(v[i])) {
      p.error = where + ": '" + tok[first + i] + "' is not a finite number";
      return p;
    }
  }
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // (w, x, y, z)
  const double n = q.norm();
  if (!(n > 1e-9)) {
    p.error = where + ": the quaternion is zero";
    return p;
  }
  q.coeffs() /= n;
  p.pose.linear() = q.toRotationMatrix();
  p.pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return p;
}

Parsed from_matrix_file(const std::string& path) {
  Parsed p;
  std::vector<std::string> lines;
  try {
    lines = files::read_lines(path);
  } catch (const Error& e) {
    p.error = e.message();
    return p;
  }
  Eigen::Matrix4d m;
  int row = 0;
  for (std::size_t ln = 0; ln < lines.size(); ++ln) {
    auto t = files::tokens(lines[ln]);
    if (t.empty()) continue;
    const std::string where = path + ":" + std::to_string(ln + 1);
    if (row == 4) {
      p.error = where + ": more than 4 rows in a 4x4 pose matrix";
      return p;
    }
    if (t.size() != 4) {
      p.error = where + ": expected 4 numbers in row " + std::to_string(row + 1) + " of a 4x4 pose matrix, found " +
                std::to_string(t.size());
      return p;
    }
    for (int c = 0; c < 4; ++c) {
      if (!files::parse_double(t[c], m(row, c)) || !std::isfinite(m(row, c))) {
        p.error = where + ": '" + t[c] + "' is not a finite number";
        return p;
      }
    }
    ++row;
  }
  if (row != 4) {
    p.error = path + ": a 4x4 pose matrix needs 4 rows, found " + std::to_string(row);
    return p;
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  // A reflection (determinant -1) is orthonormal too, and the quaternion below would silently
  // turn it into some rotation.
  if (!m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-6) ||
      !(r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-3) || !(r.determinant() > 0)) {
    p.error =
        path +
        ": not a rigid transform (the rotation is not orthonormal, is a reflection, or the last row is not 0 0 0 1)";
    return p;
  }
  // Re-orthonormalise: the files store 6-7 significant digits.
  Eigen::Quaterniond q(r);
  p.pose.linear() = q.normalized().toRotationMatrix();
  p.pose.translation() = m.topRightCorner<3, 1>();
  return p;
}

std::vector<Parsed> read_tq_lines(const std::string& path) {
  std::vector<Parsed> out;
  const auto lines = files::read_lines(path);
  for (std::size_t ln = 0; ln < lines.size(); ++ln) {
    auto t = files::tokens(lines[ln]);
    if (t.empty()) continue;
    out.push_back(from_tq(t, 0, path + ":" + std::to_string(ln + 1)));
  }
  return out;
}

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = qa.slerp(t, qb).toRotationMatrix();
  out.translation() = (1 - t) * a.translation() + t * b.translation();
  return out;
}

}  // namespace homesight::io::poses
