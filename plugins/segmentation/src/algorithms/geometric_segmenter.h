#pragma once
// The whole chapter 4 chain over shared buffers (segmentation.geometric), with the chain nodes'
// results: the distance filter, floor band, floor refinement, floor split and label image are
// three fused passes over the pixels instead of a list per stage; normals are streamed only over
// the floor band's rows, where floor removal reads them, and not at all when too few points lie
// near the calibrated floor for Algorithm 1 to re-estimate it. Wall removal, the voxel grid,
// clustering and rejection are the chain's own functions.
#include <string>
#include <vector>

#include "algorithms/candidate_rejection.h"
#include "algorithms/plane_fit.h"
#include "algorithms/settings.h"
#include "homesight/types/geometry.h"

namespace homesight::seg {

struct GeometricResult {
  CandidateSet candidates;
  PlaneCoefficients floor_plane = PlaneCoefficients(0, -1, 0, 0);
  bool floor_valid = false;    // a floor plane was given
  bool floor_refined = false;  // Algorithm 1 re-estimated it
  std::size_t floor_support = 0;
  std::size_t in_range = 0, floor_points = 0, high_points = 0, wall_points = 0, voxels = 0;
  std::size_t wall_planes = 0, walls = 0;
  LabelImage labels;
  std::vector<std::string> warnings;
};

// `calibrated` may be invalid (no floor known): floor removal is skipped, with a warning.
GeometricResult segment_geometric(const CloudView& view, const Plane& calibrated, const GeometricSettings& s);

// Warning texts shared by the chain nodes and the composite, so both report alike.
std::string warn_floor_kept(std::size_t support, long long min_points);
std::string warn_no_floor();
std::string warn_unorganized_border();
std::string warn_unorganized_normals();

}  // namespace homesight::seg
