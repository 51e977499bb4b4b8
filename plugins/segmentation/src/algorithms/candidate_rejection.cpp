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
  s.centroid =
      s.indices.empty() ? Eigen::Vector3f::Zero() : Eigen::Vector3f((sum / double(s.indices.size())).cast<float>());
  s.bbox = view.organized && !s.indices.empty() ? box : BoundingBox{};
}

CandidateSet reject_candidates(const CloudView& view, const VoxelSet& voxels,
                               const std::vector<std::vector<int>>& clusters, const RejectSettings& s,
                               const PointSet* coordinates) {
  CandidateSet out;
  out.border_checked = view.organized;
  const std::size_t nc = clusters.size();
  // Full resolution: the voxels' points in frame order give every candidate its indices
  // ascending without sorting.
  std::vector<int> cluster_of_voxel(voxels.size(), -1);
  for (std::size_t c = 0; c < nc; ++c)
    for (int v : clusters[c]) cluster_of_voxel[std::size_t(v)] = int(c);
  const std::vector<int>& points = voxels.sorted_points;
  std::vector<int> cluster_of(points.size());
  std::vector<int> count(nc, 0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int c = cluster_of_voxel[std::size_t(voxels.sorted_voxels[k])];
    cluster_of[k] = c;
    if (c >= 0) ++count[std::size_t(c)];
  }
  // Indices, centroid sums, bounding boxes and border distances, in one pass. A cluster's points
  // come in runs (an object's pixels are side by side in a row): the current run's sums live in
  // locals and go back to the cluster when the run ends — the same additions in the same order,
  // without a round trip through memory per point.
  std::vector<Segment> all(nc);
  for (std::size_t c = 0; c < nc; ++c) all[c].indices.resize(std::size_t(count[c]));
  std::vector<std::size_t> filled(nc, 0);
  std::vector<Eigen::Vector3d> sums(nc, Eigen::Vector3d::Zero());
  BoundingBox none;
  none.x0 = none.y0 = 1 << 30;
  none.x1 = none.y1 = -1;
  std::vector<BoundingBox> boxes(nc, none);
  std::vector<ViewBorder::Nearest> nearest(nc);
  const ViewBorder frustum(view.intrinsics, view.width, view.height);
  const int W = std::max(1, view.width);
  int v = 0, row_begin = 0;  // the current point's image row and its first index
  int run = -1;              // the cluster of the current run
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  BoundingBox box = none;
  ViewBorder::Nearest near;
  int* indices = nullptr;
  std::size_t n = 0;
  const bool compact = coordinates && coordinates->size() == points.size();
  const float* X = compact ? coordinates->x.data() : nullptr;
  const float* Y = compact ? coordinates->y.data() : nullptr;
  const float* Z = compact ? coordinates->z.data() : nullptr;
  auto end_run = [&] {
    if (run < 0) return;
    const std::size_t r = std::size_t(run);
    sums[r] = sum, boxes[r] = box, nearest[r] = near, filled[r] = n;
  };
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int c = cluster_of[k];
    if (c < 0) continue;
    if (c != run) {
      end_run();
      run = c;
      const std::size_t r = std::size_t(c);
      sum = sums[r], box = boxes[r], near = nearest[r], n = filled[r], indices = all[r].indices.data();
    }
    const int i = points[k];
    indices[n++] = i;
    float px, py, pz;
    if (X) {
      px = X[k], py = Y[k], pz = Z[k];
    } else {
      const auto& p = view.points[i];
      px = p.x, py = p.y, pz = p.z;
    }
    sum += Eigen::Vector3d(px, py, pz);
    if (out.border_checked) {
      if (i >= row_begin + W) v = i / W, row_begin = v * W;  // a division per row, not per point
      const int u = i - row_begin;
      box.x0 = std::min(box.x0, u), box.x1 = std::max(box.x1, u);
      box.y0 = std::min(box.y0, v), box.y1 = std::max(box.y1, v);
      frustum.add(near, px, py, pz);
    }
  }
  end_run();
  for (std::size_t c = 0; c < nc; ++c) {
    Segment& seg = all[c];
    const bool any = !seg.indices.empty();
    seg.centroid =
        any ? Eigen::Vector3f((sums[c] / double(seg.indices.size())).cast<float>()) : Eigen::Vector3f::Zero();
    seg.bbox = out.border_checked && any ? boxes[c] : BoundingBox{};
  }
  for (std::size_t c = 0; c < nc; ++c) {
    const std::size_t nv = clusters[c].size();
    const bool size_ok = nv >= std::size_t(std::max<long long>(0, s.min_voxels)) &&
                         (s.max_voxels < 0 || nv <= std::size_t(s.max_voxels));
    const bool border_ok = !out.border_checked || frustum.distance(nearest[c]) >= float(s.border_margin);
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
