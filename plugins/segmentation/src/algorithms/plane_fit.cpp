#include "algorithms/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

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

// The inlier test, as signed_distance() computes it, over the set's arrays.
inline bool inlier(float a, float b, float c, float d, float x, float y, float z, float threshold) {
  return std::fabs(a * x + b * y + c * z + d) <= threshold;
}

std::size_t count_inliers(const PointSet& pts, const PlaneCoefficients& pl, float threshold) {
  const float a = pl[0], b = pl[1], c = pl[2], d = pl[3];
  const float* X = pts.x.data();
  const float* Y = pts.y.data();
  const float* Z = pts.z.data();
  std::uint32_t n = 0;  // 32 bits: the loop vectorises 4 points wide
  for (std::size_t k = 0; k < pts.size(); ++k) n += inlier(a, b, c, d, X[k], Y[k], Z[k], threshold);
  return n;
}

// The loop both splits share: every point is written to both sides and kept on the one it
// belongs to (no branch per point: walls and objects interleave; each side has a spare slot for
// the last write). write_in(j, k) puts point k at position j of the inliers.
template <class WriteIn>
std::size_t split_points(const PointSet& pts, const PlaneCoefficients& pl, float threshold, std::size_t inliers, PointSet& out,
                         WriteIn write_in) {
  const std::size_t n = pts.size();
  out.resize(n - inliers + 1);
  const float a = pl[0], b = pl[1], c = pl[2], d = pl[3];
  std::size_t na = 0, nb = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const float x = pts.x[k], y = pts.y[k], z = pts.z[k];
    const bool t = inlier(a, b, c, d, x, y, z, threshold);
    write_in(na, k);
    out.index[nb] = pts.index[k], out.x[nb] = x, out.y[nb] = y, out.z[nb] = z;
    na += t, nb += !t;
  }
  out.resize(nb);
  return na;
}

}  // namespace

void split_by_plane(const PointSet& pts, const PlaneCoefficients& pl, float threshold, std::size_t inliers, PointSet& in,
                    PointSet& out) {
  in.resize(inliers + 1);
  in.resize(split_points(pts, pl, threshold, inliers, out, [&](std::size_t j, std::size_t k) {
    in.index[j] = pts.index[k], in.x[j] = pts.x[k], in.y[j] = pts.y[k], in.z[j] = pts.z[k];
  }));
}

void split_by_plane(const PointSet& pts, const PlaneCoefficients& pl, float threshold, std::size_t inliers,
                    std::vector<int>& in_index, PointSet& out) {
  in_index.resize(inliers + 1);
  in_index.resize(split_points(pts, pl, threshold, inliers, out, [&](std::size_t j, std::size_t k) { in_index[j] = pts.index[k]; }));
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
    const float ha = h[0], hb = h[1], hc = h[2], hd = h[3];
    std::uint32_t score = 0;  // 32 bits: the loop vectorises 4 points wide
    for (std::size_t k = 0; k < m; ++k) score += inlier(ha, hb, hc, hd, sx[k], sy[k], sz[k], thr);
    if (score > best_score) {
      best_score = score;
      best = h;
      // Adaptive stop (as PCL's RANSAC): iterations after which a better plane is unlikely.
      const double w = double(score) / double(m);
      const double miss = 1.0 - w * w * w;
      if (miss <= 0.0) needed = 0;
      else if (miss < 1.0) needed = std::log(1.0 - s.probability) / std::log(miss);
    }
  }
  if (best_score < 3) return result;

  // Least squares on the best hypothesis' inliers; keep the refit when it holds at least as many.
  PlaneAccumulator acc;
  {
    const float a = best[0], b = best[1], c = best[2], d = best[3];
    for (std::size_t k = 0; k < n; ++k) {
      const float x = candidates.x[k], y = candidates.y[k], z = candidates.z[k];
      if (inlier(a, b, c, d, x, y, z, thr)) acc.add(x, y, z);
    }
  }
  result.count = acc.count();
  PlaneCoefficients refined;
  if (acc.count() >= 3 && acc.plane(refined)) {
    const std::size_t again = count_inliers(candidates, refined, thr);
    if (again >= result.count) best = refined, result.count = again;
  }
  result.found = result.count >= 3;
  result.plane = best;
  if (s.lists && result.count > s.min_inliers) split_by_plane(candidates, best, thr, result.count, result.inliers, result.outliers);
  return result;
}

}  // namespace homesight::seg
