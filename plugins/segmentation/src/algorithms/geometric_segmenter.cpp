#include "algorithms/geometric_segmenter.h"

#include "algorithms/distance_filter.h"
#include "algorithms/euclidean_clustering.h"
#include "algorithms/floor_projection.h"
#include "algorithms/floor_removal.h"
#include "algorithms/integral_normals.h"
#include "algorithms/label_image.h"
#include "algorithms/voxel_grid.h"
#include "algorithms/wall_removal.h"

namespace homesight::seg {

std::string warn_floor_kept(std::size_t support, long long min_points) {
  return "floor not re-estimated: " + std::to_string(support) + " points near the calibrated plane have a floor-like normal (needs more than " +
         std::to_string(min_points) + "); the calibrated plane was used";
}
std::string warn_no_floor() { return "no floor plane known (calibration found none): floor removal skipped"; }
std::string warn_unorganized_border() {
  return "unorganized cloud: the field-of-view border rule of candidate rejection was skipped";
}
std::string warn_unorganized_normals() { return "unorganized cloud: no integral-image normals, the floor plane cannot be re-estimated"; }

GeometricResult segment_geometric(const CloudView& view, const Plane& calibrated, const GeometricSettings& s) {
  GeometricResult r;
  const std::vector<int> in_range = points_in_range(view, s.distance.max_distance);
  r.in_range = in_range.size();

  // Floor removal (Algorithm 1).
  FloorSplit split;
  if (calibrated.valid) {
    r.floor_valid = true;
    const std::vector<int> band = floor_band(view, in_range, calibrated.coefficients, s.floor.band);
    FloorPlane fp{calibrated.coefficients, false, 0};
    if (band.size() > std::size_t(std::max<long long>(0, s.floor.min_points))) {
      if (!view.organized) {
        r.warnings.push_back(warn_unorganized_normals());
      } else {
        thread_local std::vector<std::uint8_t> usable;
        usable.assign(view.size, 0);
        std::uint8_t* mark = usable.data();  // not through the thread_local in the loop: a TLS lookup per point
        for (int i : in_range) mark[std::size_t(i)] = 1;
        IntegralNormals& normals = IntegralNormals::for_this_thread();
        // Normals are asked for on the band only (ascending indices): its rows.
        normals.prepare(view, usable.data(), s.normals, band.front() / view.width, band.back() / view.width + 1);
        fp = refine_floor(view, band, calibrated.coefficients, s.floor,
                          [&](int i, Eigen::Vector3f& n) { return normals.normal(i, n); });
      }
    }
    if (!fp.refined) r.warnings.push_back(warn_floor_kept(fp.support, s.floor.min_points));
    r.floor_plane = fp.plane;
    r.floor_refined = fp.refined;
    r.floor_support = fp.support;
    split = split_by_floor(view, in_range, fp.plane, s.floor);
  } else {
    r.warnings.push_back(warn_no_floor());
    r.floor_plane = usable_plane(calibrated.coefficients);
    split.remaining = in_range;
  }
  r.floor_points = split.floor.size();
  r.high_points = split.high.size();

  // Wall removal (Algorithm 2), objects (§4.3.4–4.3.6).
  const WallRemoval walls = remove_walls(view, split.remaining, r.floor_plane, s.walls);
  r.wall_points = walls.walls.size();
  r.wall_planes = walls.planes.size();
  for (const auto& p : walls.planes) r.walls += p.wall;
  const VoxelSet voxels = voxelize(view, walls.remaining, s.voxels.leaf);
  r.voxels = voxels.size();
  const auto projected = project_to_plane(voxels.centroids, r.floor_plane);
  const auto clusters = euclidean_clusters(projected, r.floor_plane, s.cluster.tolerance);
  r.candidates = reject_candidates(view, voxels, clusters, s.reject);
  if (!r.candidates.border_checked && !clusters.empty()) r.warnings.push_back(warn_unorganized_border());
  r.labels = make_label_image(view, in_range, split.floor, walls.walls, r.candidates.kept, r.candidates.rejected);
  return r;
}

}  // namespace homesight::seg
