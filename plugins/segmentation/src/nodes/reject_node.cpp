// segmentation.reject — thesis §4.3.6, and the chain's label image.
#include "algorithms/candidate_rejection.h"
#include "algorithms/distance_filter.h"
#include "algorithms/geometric_segmenter.h"
#include "algorithms/label_image.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"
#include "nodes/table41.h"
#include "nodes/voxel_segments.h"

namespace homesight::seg {
namespace {

class RejectNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Candidate rejection (thesis §4.3.6): keeps clusters of min_voxels..max_voxels voxels whose every point is "
        "at least border_margin from the field of view's border, measured as the perpendicular distance to the "
        "nearest side plane of the viewing frustum; restores the candidates to full resolution through the voxel "
        "index. Also paints the label image (0 invalid, 1 floor, 2 wall, 3 object, 4 rejected — also points above "
        "the height limit —, 5 too far) from the stages' outputs. Unorganized clouds skip the border rule, with a "
        "warning in the run report.");
    c.input<Frame>("frame", "the frame");
    c.input<Segments>("voxels", "the voxels (segmentation.voxel_grid), the index back to full resolution");
    c.input<Segments>("clusters", "the clusters of voxel numbers (segmentation.cluster)");
    c.input<Indices>("in_range",
                     "the distance filter's points, for the label image (all finite points when unconnected)")
        .optional();
    c.input<Indices>("floor", "floor removal's floor points, for the label image").optional();
    c.input<Indices>("walls", "wall removal's wall points, for the label image").optional();
    c.output<Segments>("segments", "the kept object candidates: full-resolution indices, centroid, bounding box");
    c.output<Segments>("rejected", "the rejected candidates, alike");
    c.output<LabelImage>("labels", "per pixel: 0 invalid, 1 floor, 2 wall, 3 object, 4 rejected, 5 too far");
    declare_timing_output(c);
    declare_reject(c);
  }
  void configure(const Params& p) override { s_ = read_reject(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const CloudView view(frame_input(ctx));
    log_.count_frame(ctx);
    const VoxelSet voxels = segments_to_voxels(ctx, "voxels", view);
    const Segments& cl = ctx.in<Segments>("clusters");
    std::vector<std::vector<int>> clusters(cl.size());
    for (std::size_t c = 0; c < cl.size(); ++c) {
      for (int v : cl[c].indices)
        if (v < 0 || std::size_t(v) >= voxels.size())
          throw data_error("cluster " + std::to_string(c) + " names voxel " + std::to_string(v) + " of " +
                           std::to_string(voxels.size()) + ": wire the clusters made from these voxels")
              .node(ctx.node())
              .port("clusters")
              .sample(ctx.sample().id);
      clusters[c] = cl[c].indices;
    }
    CandidateSet cand = reject_candidates(view, voxels, clusters, s_);
    if (!cand.border_checked && !clusters.empty()) log_.add(ctx, warn_unorganized_border());
    auto list = [&](const char* port) { return ctx.has(port) ? checked_indices(ctx, port, view) : std::vector<int>{}; };
    const std::vector<int> in_range =
        ctx.has("in_range") ? checked_indices(ctx, "in_range", view) : points_in_range(view, 1e30);
    ctx.out<LabelImage>("labels",
                        make_label_image(view, in_range, list("floor"), list("walls"), cand.kept, cand.rejected));
    ctx.out<Segments>("segments", std::move(cand.kept));
    ctx.out<Segments>("rejected", std::move(cand.rejected));
    watch.emit(ctx);
  }
  void reset() override { log_.clear(); }
  void add_to_report(const SampleInfo& sample, const Json& share) override { log_.absorb(sample, share); }
  Json report() override { return log_.report(); }

 private:
  RejectSettings s_;
  WarningLog log_;
};

}  // namespace

void register_reject(Registry& r) { r.node<RejectNode>("segmentation.reject"); }

}  // namespace homesight::seg
