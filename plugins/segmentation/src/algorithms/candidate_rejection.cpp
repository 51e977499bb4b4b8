#include "algorithms/candidate_rejection.h"

#include <algorithm>
#include <cmath>

namespace homesight::seg {

ViewBorder::ViewBorder(const Intrinsics& k, int width, int height)
    : fx_(k.fx), fy_(k.fy), l_(k.cx + 0.5), r_(width - 0.5 - k.cx), t_(k.cy + 0.5), b_(height - 0.5 - k.cy) {
  // Left plane: x·fx + (cx + ½)·z = 0, inside positive; the others alike.
  nl_ = std::hypot(fx_, l_), nr_ = std::hypot(fx_, r_), nt_ = std::hypot(fy_, t_), nb_ = std::hypot(fy_, b_);
}

void describe_segment(const CloudView& view, Segment& s) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  BoundingBox box;
  box.x0 = box.y0 = 1 << 30;
  box.x1 = box.y1 = -1;
  for (int i : s.indices) {
    const auto& p = view.points[i];
    sum += Eigen::Vector3d(p.x, p.y, p.z);
    if (view.organized) {
      const int u = i % view.width, v = i / view.width;
      box.x0 = std::min(box.x0, u), box.x1 = std::max(box.x1, u);
      box.y0 = std::min(box.y0, v), box.y1 = std::max(box.y1, v);
    }
  }
  s.centroid = s.indices.empty() ? Eigen::Vector3f::Zero() : Eigen::Vector3f((sum / double(s.indices.size())).cast<float>());
  s.bbox = view.organized && !s.indices.empty() ? box : BoundingBox{};
}

CandidateSet reject_candidates(const CloudView& view, const VoxelSet& voxels, const std::vector<std::vector<int>>& clusters,
                               const RejectSettings& s) {
  CandidateSet out;
  out.border_checked = view.organized;
  const std::size_t nc = clusters.size();
  // Full resolution: mark each point with its cluster, then one scan in index order gives every
  // candidate its indices ascending without sorting.
  std::vector<int> cluster_of_voxel(voxels.size(), -1);
  for (std::size_t c = 0; c < nc; ++c)
    for (int v : clusters[c]) cluster_of_voxel[std::size_t(v)] = int(c);
  std::vector<int> count(nc, 0);
  int lo = int(view.size), hi = -1;
  thread_local std::vector<int> cluster_of_point;  // reused: one int per pixel
  cluster_of_point.assign(view.size, -1);
  for (std::size_t v = 0; v < voxels.size(); ++v) {
    const int c = cluster_of_voxel[v];
    if (c < 0) continue;
    for (int k = voxels.offsets[v]; k < voxels.offsets[v + 1]; ++k) {
      const int i = voxels.members[std::size_t(k)];
      cluster_of_point[std::size_t(i)] = c;
      lo = std::min(lo, i), hi = std::max(hi, i);
      ++count[std::size_t(c)];
    }
  }
  std::vector<Segment> all(nc);
  for (std::size_t c = 0; c < nc; ++c) all[c].indices.reserve(std::size_t(count[c]));
  std::vector<float> border(nc, 1e9f);
  const ViewBorder frustum(view.intrinsics, view.width, view.height);
  for (int i = lo; i <= hi; ++i) {
    const int c = cluster_of_point[std::size_t(i)];
    if (c < 0) continue;
    all[std::size_t(c)].indices.push_back(i);
    if (out.border_checked) {
      const auto& p = view.points[i];
      border[std::size_t(c)] = std::min(border[std::size_t(c)], frustum.distance(p.x, p.y, p.z));
    }
  }
  for (std::size_t c = 0; c < nc; ++c) {
    const std::size_t nv = clusters[c].size();
    const bool size_ok = nv >= std::size_t(std::max<long long>(0, s.min_voxels)) && (s.max_voxels < 0 || nv <= std::size_t(s.max_voxels));
    const bool border_ok = !out.border_checked || border[c] >= float(s.border_margin);
    describe_segment(view, all[c]);
    if (size_ok && border_ok) {
      out.kept.push_back(std::move(all[c]));
      out.kept_voxels.push_back(nv);
    } else {
      out.rejected.push_back(std::move(all[c]));
      out.rejected_voxels.push_back(nv);
    }
  }
  return out;
}

}  // namespace homesight::seg
