#include "algorithms/geometric_segmenter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "algorithms/distance_filter.h"
#include "algorithms/euclidean_clustering.h"
#include "algorithms/floor_projection.h"
#include "algorithms/floor_removal.h"
#include "algorithms/integral_normals.h"
#include "algorithms/labels.h"
#include "algorithms/point_set.h"
#include "algorithms/voxel_grid.h"
#include "algorithms/wall_removal.h"

namespace homesight::seg {

namespace {

// The composite calls the chain's stage functions in its own order and over its own buffers
// (this file owns nothing else): distance filter and floor band marked (mark_range) a few rows
// just ahead of the band's normals scan (add_band_support), which so reads their points from
// cache, then the floor split (split_marked). The band's normals are summed in index order, as
// refine_floor sums them; the scan runs from the first band row to the bottom. `refined` is
// false when the band holds no more than min_points (the sums are then unused).
FloorPlane mark_and_refine(const CloudView& view, const PlaneCoefficients& calibrated, const GeometricSettings& s,
                           std::uint8_t* mark, std::uint8_t* labels, RangePass& range) {
  const std::size_t W = std::size_t(view.width), size = view.size;
  const std::size_t chunk = 8 * W;  // rows marked at a time: 160 KB of VGA points, in L2
  std::size_t marked = 0;
  auto mark_to = [&](std::size_t end) {
    end = std::min(size, std::max(end, marked + chunk));
    if (end > marked)
      mark_range(view, marked, end, s.distance.max_distance, &calibrated, s.floor.band, mark, labels, range);
    marked = std::max(marked, end);
  };
  while (marked < size && range.band == 0) mark_to(marked + chunk);
  PlaneAccumulator acc;
  if (range.band > 0) {
    const Eigen::Vector3f nf = calibrated.head<3>();
    const float min_dot = float(s.floor.normal_dot);
    const pcl::PointXYZRGBA* points = view.points;
    const int width = view.width;
    RowNormals normals(width);
    IntegralNormals::for_this_thread().scan_prepared(
        view, mark, s.normals, int(range.first_band / W), -1,
        [&](int rows) {
          mark_to(std::size_t(rows) * W);
          return int(marked / W);
        },
        [&acc, &normals, nf, min_dot, mark, points, width](int v, const NormalRow& sums) {
          const std::size_t row = std::size_t(v) * std::size_t(width);
          add_band_support(sums, points + row, mark + row, width, nf, min_dot, normals, acc);
        });
  }
  mark_to(size);
  return floor_from_support(acc, range.band, calibrated, s.floor);
}

}  // namespace

std::string warn_floor_kept(std::size_t support, long long min_points) {
  return "floor not re-estimated: " + std::to_string(support) +
         " points near the calibrated plane have a floor-like normal (needs more than " + std::to_string(min_points) +
         "); the calibrated plane was used";
}
std::string warn_no_floor() { return "no floor plane known (calibration found none): floor removal skipped"; }
std::string warn_unorganized_border() {
  return "unorganized cloud: the field-of-view border rule of candidate rejection was skipped";
}
std::string warn_unorganized_normals() {
  return "unorganized cloud: no integral-image normals, the floor plane cannot be re-estimated";
}

namespace {

// The distance filter and floor removal (Algorithm 1) over the marks: the points that remain.
PointSet remove_floor(const CloudView& view, const Plane& calibrated, const GeometricSettings& s, std::uint8_t* mark,
                      std::uint8_t* labels, GeometricResult& r) {
  RangePass range;
  FloorPlane fp{usable_plane(calibrated.coefficients), false, 0};
  if (!calibrated.valid) {
    mark_range(view, 0, view.size, s.distance.max_distance, nullptr, s.floor.band, mark, labels, range);
    r.warnings.push_back(warn_no_floor());
  } else if (IntegralNormals::can_scan(view)) {
    fp = mark_and_refine(view, calibrated.coefficients, s, mark, labels, range);
  } else {
    fp.plane = calibrated.coefficients;
    mark_range(view, 0, view.size, s.distance.max_distance, &calibrated.coefficients, s.floor.band, mark, labels,
               range);
    if (!view.organized && range.band > std::size_t(std::max<long long>(0, s.floor.min_points)))
      r.warnings.push_back(warn_unorganized_normals());
  }
  if (calibrated.valid && !fp.refined) r.warnings.push_back(warn_floor_kept(fp.support, s.floor.min_points));
  r.in_range = range.in_range;
  r.floor_valid = calibrated.valid;
  r.floor_plane = fp.plane, r.floor_refined = fp.refined, r.floor_support = fp.support;
  SplitCounts split;
  PointSet remaining =
      split_marked(view, mark, range.in_range, calibrated.valid ? &fp.plane : nullptr, s.floor, labels, split);
  r.floor_points = split.floor, r.high_points = split.high;
  return remaining;
}

}  // namespace

GeometricResult segment_geometric(const CloudView& view, const Plane& calibrated, const GeometricSettings& s) {
  GeometricResult r;
  r.labels.width = view.width;
  r.labels.height = view.height;
  r.labels.labels.resize(view.size);
  std::uint8_t* labels = r.labels.labels.data();
  thread_local std::vector<std::uint8_t> mark_buffer;  // reused: one byte per pixel
  mark_buffer.resize(view.size);
  std::uint8_t* mark = mark_buffer.data();  // not through the thread_local in the loops: a TLS lookup per point
  const PointSet remaining = remove_floor(view, calibrated, s, mark, labels, r);

  // Wall removal (Algorithm 2), objects (§4.3.4–4.3.6).
  const WallRemoval walls = remove_walls(view, remaining, r.floor_plane, s.walls);
  r.wall_points = walls.walls.size();
  r.wall_planes = walls.planes.size();
  for (const auto& p : walls.planes) r.walls += p.wall;
  for (int i : walls.walls) labels[i] = kWall;
  const VoxelSet voxels = voxelize(view, walls.remaining, s.voxels.leaf);
  r.voxels = voxels.size();
  const auto projected = project_to_plane(voxels.centroids, r.floor_plane);
  const auto clusters = euclidean_clusters(projected, r.floor_plane, s.cluster.tolerance);
  r.candidates = reject_candidates(view, voxels, clusters, s.reject, &walls.remaining);
  if (!r.candidates.border_checked && !clusters.empty()) r.warnings.push_back(warn_unorganized_border());
  // Rejected candidates are labelled so already (in range, claimed by no earlier stage).
  for (const Segment& c : r.candidates.kept)
    for (int i : c.indices) labels[i] = kObject;
  return r;
}

}  // namespace homesight::seg
