// classifiers.ground_truth: what a classifier learns from a training frame besides its histograms
// (the object, its viewing angle and distance, which segment shows it), kept small so the cache
// holds it and a refit reads it instead of rendering the frame again.
#include "algorithms/training_view.h"
#include "homesight/registry.h"

namespace homesight::classifiers {
namespace {

class GroundTruthNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "The ground truth of a sample for its segments, for a classifier's `truth` input: the object label, "
        "object id, viewing angle and camera-to-object distance the frame carries (the offline set of §3.3: "
        "every view shows one object at a known angle and distance) and, per segment, the object's pixels in it "
        "and the share of the object's measured pixels it holds — what picks the view's segment and what "
        "`min_coverage` tests (docs/classifiers.md, \"Training views\"). A few bytes per segment, cached: a "
        "classifier that reads it (and cached segments and histograms) is refitted without rendering a frame "
        "(§5.4.1, §6.3.2 fit on the same views).");
    c.input<Frame>("frame", "the frame: object_label, object_id, viewing_angle, distance and its instance image");
    c.input<Segments>("segments",
                      "the segments the classifier reads (the truth has one entry per segment); "
                      "unconnected: the sample's facts only")
        .optional();
    c.output<ViewTruth>("truth", "the sample's ground truth, one entry per segment");
    c.cacheable();  // small, and what spares the refit a rendering
  }

  void process(ProcessContext& ctx) override {
    const Segments* segments = ctx.has("segments") ? &ctx.in<Segments>("segments") : nullptr;
    ctx.out("truth", view_truth(ctx.in<Frame>("frame"), segments));
  }
};

}  // namespace

void register_ground_truth(Registry& r) { r.node<GroundTruthNode>("classifiers.ground_truth"); }

}  // namespace homesight::classifiers
