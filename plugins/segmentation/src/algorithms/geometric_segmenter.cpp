#include "algorithms/geometric_segmenter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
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
  std::size_t first_band = 0;  // the first band pixel's index, when band > 0
};

// Finite without a branch or a library call, so that the pixel loops vectorise: x·0 is 0 for a
// finite x, NaN for an infinite or NaN one.
inline bool finite(float x) { return x * 0.f == 0.f; }

// Pass 1 (§4.3.2 and Algorithm 1 step 1): the distance filter and the band around the
// calibrated floor as one mark per pixel; labels start as invalid, too far, or rejected (what no
// later stage claims). Written without branches, the loop vectorises (four points at a time).
// Pixels [begin, end), added to r.
void mark_range(const CloudView& view, std::size_t begin, std::size_t end, double max_distance,
                const PlaneCoefficients* calibrated, double band, std::uint8_t* __restrict mark,
                std::uint8_t* __restrict labels, RangePass& r) {
  const float zmax = float(max_distance), b = calibrated ? float(band) : 0.f;  // no plane: an empty band
  const PlaneCoefficients plane = calibrated ? *calibrated : PlaneCoefficients(0, 0, 0, 0);
  const float pa = plane[0], pb = plane[1], pc = plane[2], pd = plane[3];
  const pcl::PointXYZRGBA* __restrict P = view.points;
  unsigned in_range = 0, in_band = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const float x = P[i].x, y = P[i].y, z = P[i].z;
    const bool fx = finite(x), fy = finite(y), fz = finite(z);
    // The distance filter's test (points_in_range): x and y are NaN together with z in Kinect
    // clouds, but check. The band: floor_band's |signed_distance| < band, the same arithmetic.
    const bool in = (z > 0.f) & (z <= zmax) & fx & fy;
    const bool near_floor = in & (std::fabs(pa * x + pb * y + pc * z + pd) < b);
    mark[i] = std::uint8_t(in + near_floor);               // kOut, kInRange, kInBand
    labels[i] = std::uint8_t(5 * (fx & fy & fz) - in);  // kInvalid, kTooFar, or kRejected (in ⇒ finite)
    in_range += in, in_band += near_floor;
  }
  static_assert(kOut == 0 && kInRange == 1 && kInBand == 2 && kInvalid == 0 && kTooFar == 5 && kRejected == 4,
                "mark_range computes the codes");
  if (r.band == 0 && in_band > 0)
    r.first_band = std::size_t(static_cast<const std::uint8_t*>(std::memchr(mark + begin, kInBand, end - begin)) - mark);
  r.in_range += in_range, r.band += in_band;
}

// Passes 1 and 2 (Algorithm 1 steps 1 and 2) in one sweep down the frame: the rows are marked a
// few at a time just ahead of the band's normals scan, which so reads their points from cache;
// the agreeing band points are summed for PCA in index order, as refine_floor sums them. The
// scan runs from the first band row to the bottom (rows without band points add nothing).
// `refined` is false when the band holds no more than min_points (the sums are then unused).
FloorPlane mark_and_refine(const CloudView& view, const PlaneCoefficients& calibrated, const GeometricSettings& s,
                           std::uint8_t* mark, std::uint8_t* labels, RangePass& range) {
  const std::size_t W = std::size_t(view.width), size = view.size;
  const std::size_t chunk = 8 * W;  // rows marked at a time: 160 KB of VGA points, in L2
  std::size_t marked = 0;
  auto mark_to = [&](std::size_t end) {
    end = std::min(size, std::max(end, marked + chunk));
    if (end > marked) mark_range(view, marked, end, s.distance.max_distance, &calibrated, s.floor.band, mark, labels, range);
    marked = std::max(marked, end);
  };
  while (marked < size && range.band == 0) mark_to(marked + chunk);
  PlaneAccumulator acc;
  if (range.band > 0) {
    const Eigen::Vector3f nf = calibrated.head<3>();
    const float min_dot = float(s.floor.normal_dot);
    const pcl::PointXYZRGBA* points = view.points;
    const int width = view.width;
    // Per row: the band's pixels listed, their normals computed four at a time, then the
    // agreeing ones summed in index order.
    RowNormals normals(width);
    IntegralNormals::for_this_thread().scan_prepared(
        view, mark, s.normals, int(range.first_band / W), -1,
        [&](int rows) {
          mark_to(std::size_t(rows) * W);
          return int(marked / W);
        },
        [&acc, &normals, nf, min_dot, mark, points, width](int v, const NormalRow& sums) {
          const std::size_t row = std::size_t(v) * std::size_t(width);
          const std::uint8_t* m = mark + row;
          const pcl::PointXYZRGBA* P = points + row;
          normals.list(0, width, [m](int u) { return m[u] == kInBand; });
          normals.compute(sums, P);
          PlaneAccumulator a = acc;  // a local copy the compiler keeps in registers, written back per row
          for (int j = 0; j < normals.size(); ++j) {
            const pcl::PointXYZRGBA& p = P[normals.column(j)];
            a.add_if(normals.ok(j) & floor_like(normals.nx(j), normals.ny(j), normals.nz(j), nf, min_dot), p.x, p.y, p.z);
          }
          acc = a;
        });
  }
  mark_to(size);
  if (range.band <= std::size_t(std::max<long long>(0, s.floor.min_points))) return FloorPlane{calibrated, false, 0};
  return floor_from_support(acc, calibrated, s.floor);
}

// Pass 3 (Algorithm 1 step 3): floor and too-high points labelled, the rest gathered for the
// wall stage. Chunk by chunk: the classification vectorises, and the gathering (a second, light
// loop) reads the chunk's points again while they are still in cache.
PointSet split_on_floor(const CloudView& view, const std::uint8_t* __restrict mark, std::size_t in_range,
                        const PlaneCoefficients* floor, const FloorSettings& s, std::uint8_t* __restrict labels,
                        GeometricResult& r) {
  // No floor known: every point in range remains (a plane through the camera, and limits no
  // height reaches).
  const PlaneCoefficients plane = floor ? *floor : PlaneCoefficients(0, 0, 0, 0);
  const float pa = plane[0], pb = plane[1], pc = plane[2], pd = plane[3];
  const float margin = floor ? float(s.margin) : -std::numeric_limits<float>::infinity();
  const float top = floor ? float(s.max_height) : std::numeric_limits<float>::infinity();
  const pcl::PointXYZRGBA* __restrict P = view.points;
  constexpr std::size_t kChunk = 4096;  // 128 KB of points
  std::uint8_t rest[kChunk];
  PointSet out;
  out.resize(in_range + 1);  // the most that can remain, and a spare slot (uninitialised)
  std::size_t n = 0;
  unsigned on_floor = 0, high = 0;
  const std::size_t size = view.size;  // a local: byte stores may alias the view
  for (std::size_t c0 = 0; c0 < size; c0 += kChunk) {
    const std::size_t m = std::min(kChunk, size - c0);
    const std::uint8_t* __restrict mk = mark + c0;
    std::uint8_t* __restrict lb = labels + c0;
    const pcl::PointXYZRGBA* __restrict Q = P + c0;
    for (std::size_t i = 0; i < m; ++i) {
      // split_by_floor's height: signed_distance(), the same arithmetic.
      const float h = pa * Q[i].x + pb * Q[i].y + pc * Q[i].z + pd;
      const bool in = mk[i] != kOut;
      const bool is_floor = in & (h <= margin), is_high = in & !(h <= margin) & (h > top);
      lb[i] = is_floor ? std::uint8_t(kFloor) : lb[i];
      rest[i] = in & !is_floor & !is_high;
      on_floor += is_floor, high += is_high;
    }
    // Gathered eight flags at a time: the floor and what is out of range come in long runs.
    // Within a word every point is written and kept only if it remains (no branch on the
    // interleaved walls and objects; out has a spare slot for the last write).
    auto take = [&](std::size_t i) {
      out.index[n] = int(c0 + i), out.x[n] = Q[i].x, out.y[n] = Q[i].y, out.z[n] = Q[i].z;
      n += rest[i];
    };
    std::size_t i = 0;
    for (; i + 8 <= m; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, rest + i, sizeof word);
      if (word)
        for (std::size_t j = i; j < i + 8; ++j) take(j);
    }
    for (; i < m; ++i) take(i);
  }
  r.floor_points = on_floor, r.high_points = high;
  out.resize(n);
  return out;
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
  RangePass range;
  PointSet remaining;
  if (calibrated.valid) {
    r.floor_valid = true;
    FloorPlane fp{calibrated.coefficients, false, 0};
    if (IntegralNormals::can_scan(view)) {
      fp = mark_and_refine(view, calibrated.coefficients, s, mark, labels, range);
    } else {
      mark_range(view, 0, view.size, s.distance.max_distance, &calibrated.coefficients, s.floor.band, mark, labels, range);
      if (!view.organized && range.band > std::size_t(std::max<long long>(0, s.floor.min_points)))
        r.warnings.push_back(warn_unorganized_normals());
    }
    r.in_range = range.in_range;
    if (!fp.refined) r.warnings.push_back(warn_floor_kept(fp.support, s.floor.min_points));
    r.floor_plane = fp.plane;
    r.floor_refined = fp.refined;
    r.floor_support = fp.support;
    remaining = split_on_floor(view, mark, range.in_range, &fp.plane, s.floor, labels, r);
  } else {
    mark_range(view, 0, view.size, s.distance.max_distance, nullptr, s.floor.band, mark, labels, range);
    r.in_range = range.in_range;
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
  r.candidates = reject_candidates(view, voxels, clusters, s.reject, &walls.remaining);
  if (!r.candidates.border_checked && !clusters.empty()) r.warnings.push_back(warn_unorganized_border());
  // Rejected candidates are labelled so already (in range, claimed by no earlier stage).
  for (const Segment& c : r.candidates.kept)
    for (int i : c.indices) labels[i] = kObject;
  return r;
}

}  // namespace homesight::seg
