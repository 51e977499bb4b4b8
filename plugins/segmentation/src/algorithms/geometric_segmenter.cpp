#include "algorithms/geometric_segmenter.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

// The composite's three full-frame passes. Each gives what the chain's stage functions give
// (points_in_range, floor_band, refine_floor, split_by_floor, make_label_image), computed
// pixel by pixel while the point is loaded, so a frame's 10 MB are read three times, not ten.

enum Mark : std::uint8_t { kOut = 0, kInRange = 1, kInBand = 2 };

struct RangePass {
  std::size_t in_range = 0, band = 0;
  int band_rows_begin = 0, band_rows_end = 0;  // rows holding band points
};

// Pass 1 (§4.3.2 and Algorithm 1 step 1): the distance filter and the band around the
// calibrated floor as one mark per pixel; labels start as invalid, too far, or rejected (what no
// later stage claims).
RangePass mark_range(const CloudView& view, double max_distance, const PlaneCoefficients* calibrated, double band,
                     std::uint8_t* mark, std::uint8_t* labels) {
  RangePass r;
  const float zmax = float(max_distance), b = float(band);
  const int W = std::max(1, view.width);
  int first = -1, last = -1;
  for (std::size_t i = 0; i < view.size; ++i) {
    const auto& p = view.points[i];
    // The distance filter's test (points_in_range); x and y are NaN together with z in Kinect
    // clouds, but check.
    if (!(p.z > 0.f && p.z <= zmax && std::isfinite(p.x) && std::isfinite(p.y))) {
      mark[i] = kOut;
      labels[i] = view.valid(i) ? kTooFar : kInvalid;
      continue;
    }
    ++r.in_range;
    labels[i] = kRejected;
    if (calibrated && std::fabs(signed_distance(*calibrated, p)) < b) {
      mark[i] = kInBand;
      ++r.band;
      if (first < 0) first = int(i);
      last = int(i);
    } else {
      mark[i] = kInRange;
    }
  }
  if (first >= 0) r.band_rows_begin = first / W, r.band_rows_end = last / W + 1;
  return r;
}

// Pass 2 (Algorithm 1 step 2): the normals streamed over the band's rows, the agreeing band
// points summed for PCA in index order, as refine_floor sums them.
FloorPlane refine_floor_on_band(const CloudView& view, const std::uint8_t* mark, const RangePass& range,
                                const PlaneCoefficients& calibrated, const GeometricSettings& s) {
  const Eigen::Vector3f nf = calibrated.head<3>();
  const float min_dot = float(s.floor.normal_dot);
  PlaneAccumulator acc;
  const pcl::PointXYZRGBA* points = view.points;
  const int W = view.width;
  IntegralNormals::for_this_thread().scan(
      view, mark, s.normals, range.band_rows_begin, range.band_rows_end, [&acc, nf, min_dot, mark, points, W](int v, const NormalRow& sums) {
        const std::size_t row = std::size_t(v) * std::size_t(W);
        const std::uint8_t* m = mark + row;
        const pcl::PointXYZRGBA* P = points + row;
        PlaneAccumulator a = acc;  // a local copy the compiler keeps in registers, written back per row
        for (int u = 0; u < W; ++u) {
          if (m[u] != kInBand) continue;
          float nx, ny, nz;
          bool ok;
          IntegralNormals::normal_of(sums.at(u), P[u], nx, ny, nz, ok);
          a.add_if(ok & floor_like(nx, ny, nz, nf, min_dot), P[u].x, P[u].y, P[u].z);
        }
        acc = a;
      });
  return floor_from_support(acc, calibrated, s.floor);
}

// Pass 3 (Algorithm 1 step 3): floor and too-high points labelled, the rest gathered for the
// wall stage.
PointSet split_on_floor(const CloudView& view, const std::uint8_t* mark, std::size_t in_range,
                        const PlaneCoefficients* floor, const FloorSettings& s, std::uint8_t* labels, GeometricResult& r) {
  PointSet rest;
  rest.resize(in_range);
  const float margin = float(s.margin), top = float(s.max_height);
  std::size_t n = 0;
  for (std::size_t i = 0; i < view.size; ++i) {
    if (mark[i] == kOut) continue;
    const auto& p = view.points[i];
    if (floor) {
      const float h = signed_distance(*floor, p);
      if (h <= margin) {
        labels[i] = kFloor, ++r.floor_points;
        continue;
      }
      if (h > top) {
        ++r.high_points;
        continue;
      }
    }
    rest.index[n] = int(i), rest.x[n] = p.x, rest.y[n] = p.y, rest.z[n] = p.z;
    ++n;
  }
  rest.resize(n);
  return rest;
}

}  // namespace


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
  r.labels.width = view.width;
  r.labels.height = view.height;
  r.labels.labels.resize(view.size);
  std::uint8_t* labels = r.labels.labels.data();
  thread_local std::vector<std::uint8_t> mark_buffer;  // reused: one byte per pixel
  mark_buffer.resize(view.size);
  std::uint8_t* mark = mark_buffer.data();  // not through the thread_local in the loops: a TLS lookup per point

  // Distance filter and floor removal (Algorithm 1).
  const RangePass range = mark_range(view, s.distance.max_distance, calibrated.valid ? &calibrated.coefficients : nullptr,
                                     s.floor.band, mark, labels);
  r.in_range = range.in_range;
  PointSet remaining;
  if (calibrated.valid) {
    r.floor_valid = true;
    FloorPlane fp{calibrated.coefficients, false, 0};
    if (range.band > std::size_t(std::max<long long>(0, s.floor.min_points))) {
      if (!view.organized) r.warnings.push_back(warn_unorganized_normals());
      else fp = refine_floor_on_band(view, mark, range, calibrated.coefficients, s);
    }
    if (!fp.refined) r.warnings.push_back(warn_floor_kept(fp.support, s.floor.min_points));
    r.floor_plane = fp.plane;
    r.floor_refined = fp.refined;
    r.floor_support = fp.support;
    remaining = split_on_floor(view, mark, range.in_range, &fp.plane, s.floor, labels, r);
  } else {
    r.warnings.push_back(warn_no_floor());
    r.floor_plane = usable_plane(calibrated.coefficients);
    remaining = split_on_floor(view, mark, range.in_range, nullptr, s.floor, labels, r);
  }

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
  r.candidates = reject_candidates(view, voxels, clusters, s.reject);
  if (!r.candidates.border_checked && !clusters.empty()) r.warnings.push_back(warn_unorganized_border());
  // Rejected candidates are labelled so already (in range, claimed by no earlier stage).
  for (const Segment& c : r.candidates.kept)
    for (int i : c.indices) labels[i] = kObject;
  return r;
}

}  // namespace homesight::seg
