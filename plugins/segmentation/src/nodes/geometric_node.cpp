// segmentation.geometric — the chapter 4 chain as one node.
#include "algorithms/geometric_segmenter.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"
#include "nodes/segmenter_ports.h"
#include "nodes/table41.h"

namespace homesight::seg {
namespace {

class Geometric : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "The geometric segmentation of thesis chapter 4 in one pass over shared buffers: distance filter (§4.3.2), "
        "normals (§3.3.4), floor removal (Algorithm 1), wall removal (Algorithm 2), voxel grid, floor projection "
        "(eq. 4.1), Euclidean clustering (§4.3.5) and rejection (§4.3.6) — the same parameters and results as the "
        "chain of segmentation.* nodes in pipelines/include/segmentation.yaml, faster: normals are computed only "
        "where floor removal reads them, and not at all when too few points lie near the floor.");
    declare_segmenter_ports(c);
    declare_all(c);
  }
  void configure(const Params& p) override { s_ = read_all(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const CloudView view(frame_input(ctx));
    GeometricResult r = segment_geometric(view, ctx.in<Plane>("plane"), s_);
    log_.count_frame(ctx);
    log_.add_all(ctx, r.warnings);
    emit_segmenter_outputs(ctx, std::move(r.candidates.kept), std::move(r.candidates.rejected),
                           to_plane(r.floor_plane, r.floor_valid), std::move(r.labels), watch);
  }
  void reset() override { log_.clear(); }
  void add_to_report(const SampleInfo& sample, const Json& share) override { log_.absorb(sample, share); }
  Json report() override { return log_.report(); }

 private:
  GeometricSettings s_;
  WarningLog log_;
};

}  // namespace

void register_geometric(Registry& r) { r.node<Geometric>("segmentation.geometric"); }

}  // namespace homesight::seg
