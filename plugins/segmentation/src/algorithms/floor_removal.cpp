#include "algorithms/floor_removal.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace homesight::seg {

std::vector<int> floor_band(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& calibrated,
                            double band) {
  std::vector<int> out;
  out.reserve(points.size());
  const PlaneF plane = plane_f(calibrated);
  const float b = float(band);
  for (int i : points) {
    const auto& p = view.points[i];
    if (in_band(plane, p.x, p.y, p.z, b)) out.push_back(i);
  }
  return out;
}

FloorPlane floor_from_support(const PlaneAccumulator& support, const PlaneCoefficients& calibrated, const FloorSettings& s) {
  FloorPlane out{calibrated, false, support.count()};
  PlaneCoefficients pca;
  if (support.count() > std::size_t(std::max<long long>(0, s.min_points)) && support.plane(pca)) {
    out.plane = orient_like(pca, calibrated.head<3>());
    out.refined = true;
  }
  return out;
}

void add_band_support(const NormalRow& sums, const pcl::PointXYZRGBA* P, const std::uint8_t* m, int width,
                      const Eigen::Vector3f& nf, float min_dot, RowNormals& normals, PlaneAccumulator& support) {
  normals.list(0, width, [m](int u) { return m[u] == kInBand; });
  normals.compute(sums, P);
  PlaneAccumulator a = support;  // a local copy the compiler keeps in registers, written back per row
  for (int j = 0; j < normals.size(); ++j) {
    const pcl::PointXYZRGBA& p = P[normals.column(j)];
    const bool ok = normals.ok(j), agrees = floor_like(normals.nx(j), normals.ny(j), normals.nz(j), nf, min_dot);
    a.add_if(ok & agrees, p.x, p.y, p.z);
  }
  support = a;
}

FloorSplit split_by_floor(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& floor,
                          const FloorSettings& s) {
  FloorSplit out;
  out.remaining.reserve(points.size());
  const PlaneF plane = plane_f(floor);
  const float margin = float(s.margin), top = float(s.max_height);
  for (int i : points) {
    const auto& p = view.points[i];
    const float h = plane.height(p.x, p.y, p.z);
    if (is_floor(h, margin)) out.floor.push_back(i);
    else if (is_high(h, margin, top)) out.high.push_back(i);
    else out.remaining.push_back(i);
  }
  return out;
}

PointSet split_marked(const CloudView& view, const std::uint8_t* mark, std::size_t in_range, const PlaneCoefficients* floor,
                      const FloorSettings& s, std::uint8_t* labels, SplitCounts& counts) {
  // No floor known: a plane through the camera, and limits no height reaches.
  const PlaneF plane = floor ? plane_f(*floor) : PlaneF{};
  const float margin = floor ? float(s.margin) : -std::numeric_limits<float>::infinity();
  const float top = floor ? float(s.max_height) : std::numeric_limits<float>::infinity();
  // Chunk by chunk: the classification vectorises (floor_split_marks), and the gathering (a
  // second, light loop) reads the chunk's points again while they are still in cache.
  constexpr std::size_t kChunk = 4096;  // 128 KB of points
  std::uint8_t rest[kChunk];
  PointSet out;
  out.resize(in_range + 1);  // the most that can remain, and a spare slot (uninitialised)
  std::size_t n = 0;
  counts = SplitCounts{};
  const std::size_t size = view.size;
  for (std::size_t c0 = 0; c0 < size; c0 += kChunk) {
    const std::size_t m = std::min(kChunk, size - c0);
    const pcl::PointXYZRGBA* Q = view.points + c0;
    const SplitCounts c = floor_split_marks(Q, mark + c0, m, plane, margin, top, labels + c0, rest);
    counts.floor += c.floor, counts.high += c.high;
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
  out.resize(n);
  return out;
}

}  // namespace homesight::seg
