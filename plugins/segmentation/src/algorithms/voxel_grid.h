#pragma once
// Thesis §4.3.4: a voxel grid (2 cm) thins the remaining points to one per voxel — their
// centroid — keeping each voxel's member points so candidates can be restored at full resolution.
#include <Eigen/Core>
#include <vector>

#include "algorithms/cloud_view.h"
#include "algorithms/point_set.h"

namespace homesight::seg {

struct VoxelSet {
  std::vector<Eigen::Vector3f> centroids;  // one per occupied voxel, in order of first point
  std::vector<int> offsets;                // voxel v's points: members[offsets[v] .. offsets[v+1])
  std::vector<int> members;                // indices into the frame, ascending within a voxel
  // Every member once, in ascending frame order, with its voxel: the order in which candidate
  // rejection restores candidates to full resolution, without a pass over the whole frame.
  std::vector<int> sorted_points, sorted_voxels;
  std::size_t size() const { return centroids.size(); }
  std::size_t points(std::size_t v) const { return std::size_t(offsets[v + 1] - offsets[v]); }
};

// Voxels of side `leaf` on the absolute grid floor(p / leaf) (as pcl::VoxelGrid), over `points`
// (indices into view, ascending).
VoxelSet voxelize(const CloudView& view, const std::vector<int>& points, double leaf);
// The same over points already gathered (the view gives the image width).
VoxelSet voxelize(const CloudView& view, const PointSet& points, double leaf);

// Fills `sorted_points` and `sorted_voxels` from the members, for voxel sets built from other sources
// (a point listed by two voxels belongs to the later one).
void index_members(VoxelSet& voxels, std::size_t frame_size);

}  // namespace homesight::seg
