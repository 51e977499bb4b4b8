#include "algorithms/wall_removal.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "kernels/behind_plane.h"

namespace homesight::seg {

std::size_t points_behind(const CloudView& view, const PlaneCoefficients& plane, double margin, std::size_t sample) {
  if (view.size == 0) return 0;
  const std::size_t stride = std::max<std::size_t>(1, view.size / std::max<std::size_t>(1, sample));
  return count_behind(view.points, view.size, stride, facing_camera(plane_f(plane)), float(margin)) * stride;
}

bool is_wall(const CloudView& view, const PlaneCoefficients& plane, std::size_t inliers, const PlaneCoefficients& floor,
             const WallSettings& s, std::size_t* behind) {
  if (behind) *behind = 0;
  if (!(std::fabs(plane.head<3>().dot(floor.head<3>())) < float(s.max_dot))) return false;
  if (s.max_behind >= 1.0) return true;
  // Twice the inlier distance: the sensor's noise at 3 m must not put wall points "behind".
  const std::size_t b = points_behind(view, plane, 2.0 * s.threshold);
  if (behind) *behind = b;
  return double(b) <= s.max_behind * double(inliers);
}

WallRemoval remove_walls(const CloudView& view, const PointSet& points, const PlaneCoefficients& floor,
                         const WallSettings& s) {
  WallRemoval out;
  PointSet temp;
  const PointSet* current = &points;  // the temporary cloud: `points`, then each plane's outliers
  std::mt19937_64 rng(s.seed);
  RansacSettings rs;
  rs.threshold = s.threshold;
  rs.iterations = s.iterations;
  rs.score_sample = s.score_sample;
  const std::size_t min_points = std::size_t(std::max<long long>(0, s.min_points));
  rs.min_inliers = min_points;
  rs.lists = false;  // split below: a wall keeps only its inliers' indices
  std::vector<int> walls;
  PointSet kept;  // the inliers of planes that are not walls: they stay
  for (int k = 0; k < s.max_planes && current->size() >= std::max<std::size_t>(min_points, 3); ++k) {
    RansacPlane pl = ransac_plane(*current, rs, rng);
    if (!pl.found || pl.count <= min_points) break;
    WallPlane wp{pl.plane, pl.count, false, 0};
    wp.wall = is_wall(view, pl.plane, pl.count, floor, s, &wp.behind);
    out.planes.push_back(wp);
    const float thr = float(s.threshold);
    PointSet outliers;
    if (wp.wall) {
      std::vector<int> inliers, merged;
      split_by_plane(*current, pl.plane, thr, pl.count, inliers, outliers);
      merged.reserve(walls.size() + inliers.size());
      std::merge(walls.begin(), walls.end(), inliers.begin(), inliers.end(), std::back_inserter(merged));
      walls = std::move(merged);
    } else {
      PointSet inliers;
      split_by_plane(*current, pl.plane, thr, pl.count, inliers, outliers);
      kept = merge(kept, inliers);
    }
    temp = std::move(outliers);
    current = &temp;
  }
  // What the planes left, and the planes that are not walls.
  if (!kept.empty())
    out.remaining = merge(*current, kept);
  else if (current == &temp)
    out.remaining = std::move(temp);
  else
    out.remaining = points;
  out.walls = std::move(walls);
  return out;
}

}  // namespace homesight::seg
