// segmentation.project_to_floor — thesis eq. 4.1.
#include "algorithms/floor_projection.h"
#include "homesight/types/segment.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"

namespace homesight::seg {
namespace {

class ProjectToFloor : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Projects each voxel's centroid onto the floor plane, p' = p − (n·p + d) n (thesis eq. 4.1), so parts of "
        "one object seen apart (a chair's seat and legs) fall together while objects side by side stay apart.");
    c.input<Segments>("voxels", "the voxels (segmentation.voxel_grid)");
    c.input<Plane>("plane", "the floor plane");
    c.output<Segments>("projected", "the same voxels, centroids projected onto the floor; member indices unchanged");
    declare_timing_output(c);
  }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    Segments out = ctx.in<Segments>("voxels");
    const PlaneCoefficients plane = usable_plane(ctx.in<Plane>("plane").coefficients);
    for (auto& s : out) s.centroid = project_to_plane(s.centroid, plane);
    ctx.out<Segments>("projected", std::move(out));
    watch.emit(ctx);
  }
};

}  // namespace

void register_project_to_floor(Registry& r) { r.node<ProjectToFloor>("segmentation.project_to_floor"); }

}  // namespace homesight::seg
