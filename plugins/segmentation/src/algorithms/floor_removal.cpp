#include "algorithms/floor_removal.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "algorithms/labels.h"

namespace homesight::seg {

namespace {

// The chain's stages take index lists, the kernels runs of points: the listed points are copied
// a chunk at a time (the composite runs the kernels on the frame's pixels in place).
constexpr std::size_t kListChunk = 256;

std::size_t gather_chunk(const CloudView& view, const std::vector<int>& points, std::size_t c0,
                         pcl::PointXYZRGBA* chunk) {
  const std::size_t m = std::min(kListChunk, points.size() - c0);
  for (std::size_t k = 0; k < m; ++k) chunk[k] = view.points[points[c0 + k]];
  return m;
}

}  // namespace

std::vector<int> floor_band(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& calibrated,
                            double band) {
  std::vector<int> out;
  out.reserve(points.size());
  const PlaneF plane = plane_f(calibrated);
  const float b = float(band), zmax = std::numeric_limits<float>::infinity();  // the points are filtered already
  pcl::PointXYZRGBA chunk[kListChunk];
  std::uint8_t mark[kListChunk], labels[kListChunk];
  for (std::size_t c0 = 0; c0 < points.size(); c0 += kListChunk) {
    const std::size_t m = gather_chunk(view, points, c0, chunk);
    range_band_marks(chunk, m, zmax, plane, b, mark, labels);
    for (std::size_t k = 0; k < m; ++k)
      if (mark[k] == kInBand) out.push_back(points[c0 + k]);
  }
  return out;
}

void add_band_support(const NormalRow& sums, const pcl::PointXYZRGBA* P, const std::uint8_t* m, int width,
                      const Eigen::Vector3f& nf, float min_dot, RowNormals& normals, PlaneAccumulator& support) {
  normals.list(0, width, [m](int u) { return m[u] == kInBand; });
  normals.compute(sums, P);
  add_floor_support(P, normals.band(), nf, min_dot, support);
}

FloorSplit split_by_floor(const CloudView& view, const std::vector<int>& points, const PlaneCoefficients& floor,
                          const FloorSettings& s) {
  FloorSplit out;
  out.remaining.reserve(points.size());
  const PlaneF plane = plane_f(floor);
  const float margin = float(s.margin), top = float(s.max_height);
  pcl::PointXYZRGBA chunk[kListChunk];
  std::uint8_t mark[kListChunk], labels[kListChunk], rest[kListChunk];
  std::fill(mark, mark + kListChunk, std::uint8_t(kInRange));
  for (std::size_t c0 = 0; c0 < points.size(); c0 += kListChunk) {
    const std::size_t m = gather_chunk(view, points, c0, chunk);
    std::fill(labels, labels + m, std::uint8_t(kRejected));
    floor_split_marks(chunk, mark, m, plane, margin, top, labels, rest);
    for (std::size_t k = 0; k < m; ++k) {
      const int i = points[c0 + k];
      if (labels[k] == kFloor)
        out.floor.push_back(i);
      else if (rest[k])
        out.remaining.push_back(i);
      else
        out.high.push_back(i);
    }
  }
  return out;
}

PointSet split_marked(const CloudView& view, const std::uint8_t* mark, std::size_t in_range,
                      const PlaneCoefficients* floor, const FloorSettings& s, std::uint8_t* labels,
                      SplitCounts& counts) {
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
