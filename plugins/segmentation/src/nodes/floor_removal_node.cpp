// segmentation.floor_removal — thesis §4.3.3, Algorithm 1.
#include "algorithms/distance_filter.h"
#include "algorithms/floor_removal.h"
#include "algorithms/geometric_segmenter.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"
#include "nodes/table41.h"

namespace homesight::seg {
namespace {

class FloorRemoval : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Algorithm 1 (thesis §4.3.3): the points within floor_band of the calibrated plane whose normal agrees "
        "with it (normal · floor normal > floor_normal_dot) re-estimate the plane by PCA when there are more than "
        "floor_min_points of them — else the calibrated plane is kept, with a warning (no floor visible). Then "
        "points below the plane or at most floor_margin above it are floor, those above max_height are removed, "
        "the rest go on.");
    c.input<Frame>("frame", "the frame");
    c.input<Plane>("plane", "the calibrated floor plane (segmentation.calibrate_floor)");
    c.input<Normals>("normals", "the frame's normals (segmentation.normals)");
    c.input<Indices>("indices", "the points to split (the distance filter's); every finite point when unconnected")
        .optional();
    c.output<Indices>("indices", "the points that are neither floor nor too high, ascending");
    c.output<Indices>("floor", "the floor points");
    c.output<Plane>("plane", "the refined floor plane (the calibrated one when it could not be re-estimated)");
    declare_timing_output(c);
    declare_floor(c);
  }
  void configure(const Params& p) override { s_ = read_floor(p); }
  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const Frame& f = frame_input(ctx);
    const CloudView view(f);
    log_.count_frame(ctx);
    const std::vector<int> points =
        ctx.has("indices") ? checked_indices(ctx, "indices", view) : points_in_range(view, 1e30);
    const Plane& calibrated = ctx.in<Plane>("plane");
    const auto& normals = ctx.in<Normals>("normals").normals;
    if (!normals || normals->size() != view.size)
      throw data_error("normals (" + std::to_string(normals ? normals->size() : 0) + ") do not match the frame's " +
                       std::to_string(view.size) + " points: wire segmentation.normals on the same frame")
          .node(ctx.node())
          .port("normals")
          .sample(ctx.sample().id);
    FloorSplit split;
    Plane refined = calibrated;
    if (!calibrated.valid) {
      log_.add(ctx, warn_no_floor());
      refined = to_plane(usable_plane(calibrated.coefficients), false);
      split.remaining = points;
    } else {
      const std::vector<int> band = floor_band(view, points, calibrated.coefficients, s_.band);
      const FloorPlane fp = refine_floor(view, band, calibrated.coefficients, s_, [&](int i, Eigen::Vector3f& n) {
        n = (*normals)[std::size_t(i)].getNormalVector3fMap();
        return n.allFinite();
      });
      if (!fp.refined) log_.add(ctx, warn_floor_kept(fp.support, s_.min_points));
      refined = to_plane(fp.plane, true);
      split = split_by_floor(view, points, fp.plane, s_);
    }
    ctx.out<Indices>("indices", Indices{std::move(split.remaining)});
    ctx.out<Indices>("floor", Indices{std::move(split.floor)});
    ctx.out<Plane>("plane", refined);
    watch.emit(ctx);
  }
  void reset() override { log_.clear(); }
  void add_to_report(const SampleInfo& sample, const Json& share) override { log_.absorb(sample, share); }
  Json report() override { return log_.report(); }

 private:
  FloorSettings s_;
  WarningLog log_;
};

}  // namespace

void register_floor_removal(Registry& r) { r.node<FloorRemoval>("segmentation.floor_removal"); }

}  // namespace homesight::seg
