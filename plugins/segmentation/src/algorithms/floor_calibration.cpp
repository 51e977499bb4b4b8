#include "algorithms/floor_calibration.h"

#include <algorithm>
#include <cmath>

namespace homesight::seg {

namespace {

// A regular subsample of a view's finite points, at most `max_points`.
std::vector<int> sample_points(const CloudView& v, std::size_t max_points) {
  std::size_t finite = 0;
  for (std::size_t i = 0; i < v.size; ++i) finite += v.valid(i);
  const std::size_t step = std::max<std::size_t>(1, (finite + max_points - 1) / std::max<std::size_t>(1, max_points));
  std::vector<int> out;
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size; ++i)
    if (v.valid(i) && (k++ % step) == 0) out.push_back(int(i));
  return out;
}

bool upright(const PlaneCoefficients& pl, const FloorSearch& s) {
  // Signed: oriented towards the camera, a floor's normal points up; a ceiling's points down.
  return pl.head<3>().dot(s.up.normalized()) >= std::cos(float(s.max_tilt));
}

// Planes out of one view, largest first.
std::vector<RansacPlane> planes_of(const CloudView& v, const std::vector<int>& indices, const FloorSearch& s,
                                   int max_planes, std::mt19937_64& rng) {
  PointSet pts = gather(v, indices);
  RansacSettings rs;
  rs.threshold = s.threshold;
  rs.iterations = s.iterations;
  rs.score_sample = 3000;
  std::vector<RansacPlane> out;
  const std::size_t min_support = std::max<std::size_t>(50, pts.size() / 50);
  rs.min_inliers = min_support - 1;
  for (int k = 0; k < max_planes && pts.size() >= min_support; ++k) {
    RansacPlane pl = ransac_plane(pts, rs, rng);
    if (!pl.found || pl.count < min_support) break;
    pts = std::move(pl.outliers);
    pl.inliers = PointSet{};  // the callers want the plane and its count
    pl.plane = orient_towards_camera(pl.plane);
    out.push_back(std::move(pl));
  }
  return out;
}

}  // namespace

FloorFound calibrate_floor(const std::vector<const CloudView*>& frames, const FloorSearch& s) {
  FloorFound f;
  // Merge the frames' points into one view so one RANSAC sees them all.
  std::vector<pcl::PointXYZRGBA> merged;
  const std::size_t per_frame =
      std::max<std::size_t>(1, std::size_t(s.max_points) / std::max<std::size_t>(1, frames.size()));
  for (const CloudView* v : frames) {
    if (!v || !v->points) continue;
    for (int i : sample_points(*v, per_frame)) merged.push_back(v->points[i]);
  }
  if (merged.size() < 3) {
    f.reason = "the calibration frames have no finite points";
    return f;
  }
  CloudView mv;
  mv.points = merged.data();
  mv.size = merged.size();
  mv.width = int(merged.size());
  mv.height = 1;
  std::vector<int> all(merged.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  std::mt19937_64 rng(s.seed);
  for (const auto& pl : planes_of(mv, all, s, 3, rng)) {
    if (!upright(pl.plane, s)) continue;
    f.found = true;
    f.plane = pl.plane;
    f.support = pl.count;
    return f;
  }
  f.reason = "no plane within the tilt limit of the up axis in the calibration frames";
  return f;
}

FloorFound find_floor_in_frame(const CloudView& frame, const FloorSearch& s) {
  FloorFound f;
  std::vector<int> pts = sample_points(frame, std::size_t(std::max(3, s.max_points)));
  if (pts.size() < 3) {
    f.reason = "the frame has no finite points";
    return f;
  }
  std::mt19937_64 rng(s.seed);
  std::vector<RansacPlane> up;
  for (auto& pl : planes_of(frame, pts, s, 6, rng))
    if (upright(pl.plane, s)) up.push_back(std::move(pl));
  if (up.empty()) {
    f.reason = "no plane within the tilt limit of the up axis";
    return f;
  }
  std::size_t largest = 0;
  for (const auto& pl : up) largest = std::max(largest, pl.count);
  // Lowest along up = the camera highest above it: the largest signed distance of the camera.
  const RansacPlane* best = nullptr;
  for (const auto& pl : up)
    if (3 * pl.count >= largest && (!best || pl.plane[3] > best->plane[3])) best = &pl;
  f.found = true;
  f.plane = best->plane;
  f.support = best->count;
  return f;
}

}  // namespace homesight::seg
