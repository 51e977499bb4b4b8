#include "algorithms/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "kernels/plane_inliers.h"

namespace homesight::seg {

PlaneCoefficients orient_towards_camera(PlaneCoefficients pl) {
  if (pl[3] < 0) pl = -pl;
  return pl;
}

PlaneCoefficients orient_like(PlaneCoefficients pl, const Eigen::Vector3f& reference) {
  if (pl.head<3>().dot(reference) < 0) pl = -pl;
  return pl;
}

PlaneCoefficients usable_plane(const Eigen::Vector4f& c) {
  if (c.allFinite() && std::fabs(c.head<3>().norm() - 1.f) < 1e-3f) return c;
  return PlaneCoefficients(0, -1, 0, 0);
}

bool PlaneAccumulator::plane(PlaneCoefficients& out) const {
  if (n_ < 3) return false;
  const double inv = 1.0 / double(n_);
  const double sxx = ss_xx_xy_[0], sxy = ss_xx_xy_[1], sxz = ss_xz_yz_[0], syz = ss_xz_yz_[1];
  const double syy = ss_yy_zz_[0], szz = ss_yy_zz_[1];
  const Eigen::Vector3d mean(s_xy_[0] * inv, s_xy_[1] * inv, s_z_[0] * inv);
  const double ss[3][3] = {{sxx, sxy, sxz}, {sxy, syy, syz}, {sxz, syz, szz}};
  Eigen::Matrix3d cov;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) cov(i, j) = cov(j, i) = ss[i][j] * inv - mean[i] * mean[j];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success) return false;
  const Eigen::Vector3d normal = es.eigenvectors().col(0);  // smallest eigenvalue first
  if (!normal.allFinite() || normal.norm() < 0.5) return false;
  out = PlaneCoefficients(float(normal[0]), float(normal[1]), float(normal[2]), float(-normal.dot(mean)));
  return true;
}

namespace {

bool plane_through(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                   PlaneCoefficients& out) {
  Eigen::Vector3f n = (b - a).cross(c - a);
  const float len = n.norm();
  if (!(len > 1e-9f)) return false;  // collinear (or NaN)
  n /= len;
  out = PlaneCoefficients(n[0], n[1], n[2], -n.dot(a));
  return true;
}

std::size_t inliers_in(const PointSet& pts, const PlaneCoefficients& pl, float threshold) {
  return count_inliers(pts.x.data(), pts.y.data(), pts.z.data(), pts.size(), plane_f(pl), threshold);
}

}  // namespace

void split_by_plane(const PointSet& pts, const PlaneCoefficients& pl, float threshold, std::size_t inliers,
                    PointSet& in, PointSet& out) {
  in.resize(inliers + 1);
  out.resize(pts.size() - inliers + 1);
  const std::size_t na =
      split_inliers(pts.index.data(), pts.x.data(), pts.y.data(), pts.z.data(), pts.size(), plane_f(pl), threshold,
                    PointArrays{in.index.data(), in.x.data(), in.y.data(), in.z.data()},
                    PointArrays{out.index.data(), out.x.data(), out.y.data(), out.z.data()});
  in.resize(na);
  out.resize(pts.size() - na);
}

void split_by_plane(const PointSet& pts, const PlaneCoefficients& pl, float threshold, std::size_t inliers,
                    std::vector<int>& in_index, PointSet& out) {
  in_index.resize(inliers + 1);
  out.resize(pts.size() - inliers + 1);
  const std::size_t na = split_inliers(pts.index.data(), pts.x.data(), pts.y.data(), pts.z.data(), pts.size(),
                                       plane_f(pl), threshold, PointArrays{in_index.data(), nullptr, nullptr, nullptr},
                                       PointArrays{out.index.data(), out.x.data(), out.y.data(), out.z.data()});
  in_index.resize(na);
  out.resize(pts.size() - na);
}

RansacPlane ransac_plane(const PointSet& candidates, const RansacSettings& s, std::mt19937_64& rng) {
  RansacPlane result;
  if (candidates.size() < 3) return result;

  // The scoring sample: every candidate when few, else a random draw (with replacement); kept
  // as separate coordinate arrays so that scoring a hypothesis is one vectorised loop.
  const std::size_t n = candidates.size();
  const bool subsample = s.score_sample > 0 && n > std::size_t(s.score_sample);
  const std::size_t m = subsample ? std::size_t(s.score_sample) : n;
  std::vector<float> sx(m), sy(m), sz(m);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = subsample ? pick(rng) : k;
    sx[k] = candidates.x[j], sy[k] = candidates.y[j], sz[k] = candidates.z[j];
  }
  auto sample = [&](std::size_t k) { return Eigen::Vector3f(sx[k], sy[k], sz[k]); };

  const float thr = float(s.threshold);
  std::uniform_int_distribution<std::size_t> pick_sample(0, m - 1);
  PlaneCoefficients best;
  std::size_t best_score = 0;
  double needed = double(s.iterations);
  for (int it = 0; it < s.iterations && double(it) < needed; ++it) {
    PlaneCoefficients h;
    const std::size_t a = pick_sample(rng), b = pick_sample(rng), c = pick_sample(rng);
    if (!plane_through(sample(a), sample(b), sample(c), h)) continue;
    const std::size_t score = count_inliers(sx.data(), sy.data(), sz.data(), m, plane_f(h), thr);
    if (score > best_score) {
      best_score = score;
      best = h;
      // Adaptive stop (as PCL's RANSAC): iterations after which a better plane is unlikely.
      const double w = double(score) / double(m);
      const double miss = 1.0 - w * w * w;
      if (miss <= 0.0)
        needed = 0;
      else if (miss < 1.0)
        needed = std::log(1.0 - s.probability) / std::log(miss);
    }
  }
  if (best_score < 3) return result;

  // Least squares on the best hypothesis' inliers; keep the refit when it holds at least as many.
  PlaneAccumulator acc;
  add_inliers(candidates.x.data(), candidates.y.data(), candidates.z.data(), n, plane_f(best), thr, acc);
  result.count = acc.count();
  PlaneCoefficients refined;
  if (acc.count() >= 3 && acc.plane(refined)) {
    const std::size_t again = inliers_in(candidates, refined, thr);
    if (again >= result.count) best = refined, result.count = again;
  }
  result.found = result.count >= 3;
  result.plane = best;
  if (s.lists && result.count > s.min_inliers)
    split_by_plane(candidates, best, thr, result.count, result.inliers, result.outliers);
  return result;
}

}  // namespace homesight::seg
