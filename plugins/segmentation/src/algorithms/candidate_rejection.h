#pragma once
// Thesis §4.3.6: rejection of candidates the recogniser cannot use, and their restoration to
// full resolution through the voxel index.
#include <algorithm>
#include <string>
#include <vector>

#include "algorithms/point_set.h"
#include "algorithms/settings.h"
#include "algorithms/voxel_grid.h"
#include "homesight/types/segment.h"

namespace homesight::seg {

// The perpendicular distance (m) from a point to the nearest side plane of the camera's viewing
// frustum — the four planes through the optical centre and the image's outer pixel edges
// (u = −½, u = W − ½, v = −½, v = H − ½). Negative outside the field of view. A candidate's
// distance is the least over its points: each plane's unnormalised distance is folded into a
// running minimum (`Nearest`), and the planes' norms divide once per candidate — dividing by a
// positive constant keeps the order, so this is the minimum of the points' distances, exactly.
class ViewBorder {
 public:
  ViewBorder(const Intrinsics& k, int width, int height);
  struct Nearest {
    double left = 1e300, right = 1e300, top = 1e300, bottom = 1e300;
  };
  void add(Nearest& m, float x, float y, float z) const {
    m.left = std::min(m.left, x * fx_ + l_ * z), m.right = std::min(m.right, r_ * z - x * fx_);
    m.top = std::min(m.top, y * fy_ + t_ * z), m.bottom = std::min(m.bottom, b_ * z - y * fy_);
  }
  float distance(const Nearest& m) const {
    return float(std::min(std::min(m.left / nl_, m.right / nr_), std::min(m.top / nt_, m.bottom / nb_)));
  }
  float distance(float x, float y, float z) const {
    Nearest m;
    add(m, x, y, z);
    return distance(m);
  }

 private:
  double fx_, fy_, l_, r_, t_, b_;  // focal lengths; the principal point's distances to the edges
  double nl_, nr_, nt_, nb_;        // the planes' norms
};

struct CandidateSet {
  Segments kept, rejected;  // full resolution; candidates in cluster order
  std::vector<std::size_t> kept_voxels, rejected_voxels;
  bool border_checked = true;  // false: the cloud is unorganized, the border rule was skipped
};

// A candidate is kept when it has min_voxels..max_voxels voxels and every one of its points is
// at least border_margin from the view border (a candidate cut by the border is a partial
// view). `clusters` hold voxel numbers. Unorganized clouds skip the border rule. `coordinates`,
// when given, are voxels.sorted_points with their coordinates (the set the voxels were made
// of): read from there rather than from the frame, whose 32-byte points lie megabytes apart.
CandidateSet reject_candidates(const CloudView& view, const VoxelSet& voxels,
                               const std::vector<std::vector<int>>& clusters, const RejectSettings& s,
                               const PointSet* coordinates = nullptr);

// Fill a segment's centroid (mean of its points) and image bounding box from its indices.
void describe_segment(const CloudView& view, Segment& s);

}  // namespace homesight::seg
