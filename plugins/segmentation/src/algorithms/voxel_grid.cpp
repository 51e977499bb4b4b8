#include "algorithms/voxel_grid.h"

#include <algorithm>
#include <cmath>

#include "algorithms/flat_hash.h"
#include "kernels/voxel_cells.h"

namespace homesight::seg {

VoxelSet voxelize(const CloudView& view, const std::vector<int>& points, double leaf) {
  return voxelize(view, gather(view, points), leaf);
}

VoxelSet voxelize(const CloudView& /*view*/, const PointSet& points, double leaf) {
  VoxelSet out;
  const std::size_t n = points.size();
  if (n == 0) {
    out.offsets.push_back(0);
    return out;
  }
  // `points` ascending (callers' contract) keeps `out.sorted_points` ascending.
  FlatIdMap cells(n / 16 + 64);  // a 2 cm voxel holds tens of Kinect points; the map grows if not
  std::vector<int> voxel_of(n);
  // The cells first, in one loop over the coordinate arrays that vectorises. The arrays are
  // kept per thread: fresh, their megabytes are page faults every frame under glibc's default
  // allocator policy.
  thread_local Buffer<std::uint32_t> cell_buffer;
  cell_buffer.resize(3 * n);
  std::uint32_t *cells_x = cell_buffer.data(), *cells_y = cells_x + n, *cells_z = cells_y + n;
  voxel_cells(n, float(1.0 / leaf), points.x.data(), points.y.data(), points.z.data(), cells_x, cells_y, cells_z);
  // Every point's cell from the hash map, then the centroid sums in the points' order. (Trying
  // the previous point's and the pixel above's cell first saved hash probes but not time: voxel
  // runs along a row are a few pixels long, and the branches were mispredicted.)
  std::vector<Eigen::Vector3d> sums;
  sums.reserve(n / 8 + 16);
  for (std::size_t k = 0; k < n; ++k) {
    const int voxel = cells.insert(FlatIdMap::offset_cell_key(cells_x[k], cells_y[k], cells_z[k]));
    if (std::size_t(voxel) == sums.size()) sums.emplace_back(Eigen::Vector3d::Zero());
    voxel_of[k] = voxel;
  }
  for (std::size_t k = 0; k < n; ++k)
    sums[std::size_t(voxel_of[k])] += Eigen::Vector3d(points.x[k], points.y[k], points.z[k]);
  const std::size_t nv = cells.size();
  // Counting sort of the points by voxel (stable, so members stay ascending).
  out.offsets.resize(nv + 1);
  out.members.resize(n);
  voxel_members(voxel_of.data(), points.index.data(), n, nv, out.offsets.data(), out.members.data());
  out.centroids.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) out.centroids[v] = (sums[v] / double(out.points(v))).cast<float>();
  out.sorted_points.assign(points.index.begin(), points.index.end());
  out.sorted_voxels = std::move(voxel_of);
  return out;
}

void index_members(VoxelSet& voxels, std::size_t frame_size) {
  std::vector<int> voxel_at(frame_size, -1);
  for (std::size_t v = 0; v < voxels.size(); ++v)
    for (int k = voxels.offsets[v]; k < voxels.offsets[v + 1]; ++k)
      voxel_at[std::size_t(voxels.members[std::size_t(k)])] = int(v);
  voxels.sorted_points.clear();
  voxels.sorted_voxels.clear();
  for (std::size_t i = 0; i < frame_size; ++i)
    if (voxel_at[i] >= 0) voxels.sorted_points.push_back(int(i)), voxels.sorted_voxels.push_back(voxel_at[i]);
}

}  // namespace homesight::seg
