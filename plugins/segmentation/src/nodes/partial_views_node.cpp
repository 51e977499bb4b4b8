// segmentation.partial_views — while a classifier is trained, adds to each candidate copies of
// it as the image's border would cut it, so the classifier learns cut views too.
#include <string>
#include <vector>

#include "algorithms/partial_views.h"
#include "homesight/types/segment.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"

namespace homesight::seg {
namespace {

class PartialViewsNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Training views of objects cut by the image's border. While a fit pass collects training samples, each "
        "candidate is followed by its parts: for every side in `sides` and fraction in `keep`, the points on the "
        "far side of a line parallel to that border, keeping that fraction of the candidate's bounding box (a "
        "robot sees near and big objects so; offline views show them whole). Parts carry part_of = their "
        "candidate's index; classifiers learn each part as a view of the candidate's object. In the run the "
        "segments pass unchanged (phase: fit), or get their parts too (phase: always, to look at them). Unorganized "
        "clouds and segments without a bounding box "
        "get no parts.");
    c.input<Frame>("frame", "the frame the segments index (organized: parts are cut in image columns and rows)");
    c.input<Segments>("segments", "candidates with bounding boxes");
    c.output<Segments>("segments", "the candidates in their order, then every part (part_of >= 0)");
    c.param_list("keep", Json::array({0.5, 0.7}),
                 "fractions of the candidate's image width (or height) each part "
                 "keeps, each in (0, 1)");
    c.param_list("sides", Json::array({"left", "right"}), "image borders that cut: left, right, top, bottom");
    c.param_int("min_points", 200, "parts with fewer points are not made").min(1);
    c.param_enum("phase", "fit", {"fit", "always"}, "fit: parts only in fit passes; always: in the run too");
    c.phase_aware();
  }

  void configure(const Params& p) override {
    settings_.keep = p.numbers("keep");
    for (double k : settings_.keep)
      if (!(k > 0.0 && k < 1.0))
        throw config_error("every 'keep' fraction must lie in (0, 1), got " + std::to_string(k))
            .node(p.node())
            .param("keep");
    settings_.sides.clear();
    for (const auto& s : p.strings("sides")) {
      if (s == "left")
        settings_.sides.push_back(ImageSide::Left);
      else if (s == "right")
        settings_.sides.push_back(ImageSide::Right);
      else if (s == "top")
        settings_.sides.push_back(ImageSide::Top);
      else if (s == "bottom")
        settings_.sides.push_back(ImageSide::Bottom);
      else
        throw config_error("unknown side '" + s + "' (left, right, top, bottom)").node(p.node()).param("sides");
    }
    settings_.min_points = std::size_t(p.integer("min_points"));
    always_ = p.string("phase") == "always";
  }

  void process(ProcessContext& ctx) override {
    const Frame& frame = frame_input(ctx);
    if (!ctx.fitting() && !always_) {
      ctx.output("segments", ctx.input("segments"));  // the same value, not a copy
      return;
    }
    Segments out = ctx.in<Segments>("segments");
    const CloudView view(frame);
    const std::size_t candidates = out.size();
    for (std::size_t k = 0; k < candidates; ++k) {
      if (out[k].part_of >= 0) continue;  // parts are not cut again
      Segments parts = partial_views(view, out[k], int(k), settings_);
      for (auto& part : parts) out.push_back(std::move(part));
    }
    ctx.out<Segments>("segments", std::move(out));
  }

 private:
  PartialViewSettings settings_;
  bool always_ = false;
};

}  // namespace

void register_partial_views(Registry& r) { r.node<PartialViewsNode>("segmentation.partial_views"); }

}  // namespace homesight::seg
