// segmentation.voxel_grid — thesis §4.3.4.
#include "algorithms/candidate_rejection.h"
#include "algorithms/voxel_grid.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"
#include "nodes/table41.h"
#include "nodes/voxel_segments.h"

namespace homesight::seg {
namespace {

class VoxelGridNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "A voxel grid (thesis §4.3.4) on the absolute grid floor(p / voxel_size), as pcl::VoxelGrid: one voxel "
        "per occupied cube, its centroid the mean of its points, and its member points kept — the index back to "
        "full resolution that segmentation.reject uses.");
    c.input<Frame>("frame", "the frame");
    c.input<Indices>("indices", "the points to thin (after wall removal)");
    c.output<Segments>(
        "voxels", "one Segment per voxel: its member points (frame indices) and centroid, in order of first point");
    declare_timing_output(c);
    declare_voxels(c);
  }
  void configure(const Params& p) override { s_ = read_voxels(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const CloudView view(frame_input(ctx));
    ctx.out<Segments>("voxels",
                      voxels_to_segments(view, voxelize(view, checked_indices(ctx, "indices", view), s_.leaf)));
    watch.emit(ctx);
  }

 private:
  VoxelSettings s_;
};

}  // namespace

void register_voxel_grid(Registry& r) { r.node<VoxelGridNode>("segmentation.voxel_grid"); }

}  // namespace homesight::seg
