#include "nodes/voxel_segments.h"

#include "algorithms/candidate_rejection.h"

namespace homesight::seg {

Segments voxels_to_segments(const CloudView& view, const VoxelSet& voxels) {
  Segments out(voxels.size());
  for (std::size_t v = 0; v < voxels.size(); ++v) {
    Segment& s = out[v];
    s.indices.assign(voxels.members.begin() + voxels.offsets[v], voxels.members.begin() + voxels.offsets[v + 1]);
    s.centroid = voxels.centroids[v];
    if (view.organized) {
      const int i = s.indices.front();
      s.bbox = BoundingBox{i % view.width, i / view.width, i % view.width, i / view.width};
      for (int j : s.indices) {
        const int u = j % view.width, w = j / view.width;
        s.bbox.x0 = std::min(s.bbox.x0, u), s.bbox.x1 = std::max(s.bbox.x1, u);
        s.bbox.y0 = std::min(s.bbox.y0, w), s.bbox.y1 = std::max(s.bbox.y1, w);
      }
    }
  }
  return out;
}

VoxelSet segments_to_voxels(const ProcessContext& ctx, const std::string& port, const CloudView& view) {
  const Segments& segs = ctx.in<Segments>(port);
  VoxelSet v;
  v.offsets.reserve(segs.size() + 1);
  v.offsets.push_back(0);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    for (int i : segs[k].indices) {
      if (i < 0 || std::size_t(i) >= view.size)
        throw data_error("voxel " + std::to_string(k) + " on port '" + port + "' holds index " + std::to_string(i) +
                         ", outside the frame's " + std::to_string(view.size) + " points")
            .node(ctx.node())
            .port(port)
            .sample(ctx.sample().id);
      v.members.push_back(i);
    }
    v.offsets.push_back(int(v.members.size()));
    v.centroids.push_back(segs[k].centroid);
  }
  index_members(v, view.size);
  return v;
}

}  // namespace homesight::seg
