// segmentation.mask — a frame that shows one object (a dataset's crop, a segmented view) as one
// segment: its labelled points, or all its measured points.
#include <algorithm>
#include <atomic>
#include <string>
#include <vector>

#include "homesight/types/segment.h"
#include "nodes/node_support.h"
#include "homesight/registry.h"

namespace homesight::seg {
namespace {

class MaskNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "One segment per frame, for frames that already show a single object (the Washington RGB-D crops of "
        "io.washington_rgbd, a pre-segmented view): the points whose instance label is non-zero (source: labels), or "
        "every point with finite coordinates (source: valid); auto takes the labels when the frame has an instance "
        "image. Only measured points are kept (a labelled pixel without depth is left out). A frame with fewer than "
        "min_points such points gives no segment, and the run report counts it with a warning.");
    c.input<Frame>("frame", "the frame: an organized cloud for the bounding box; its instance image for source labels");
    c.output<Segments>("segments",
                       "zero or one segment: ascending full-resolution indices, centroid (camera frame, metres) and, "
                       "for an organized cloud, the pixel bounding box");
    declare_timing_output(c);
    c.param_enum("source", "auto", {"auto", "labels", "valid"},
                 "labels: the points with instance label != 0 (a frame without an instance image is a data error); "
                 "valid: every point with finite coordinates; auto: labels when the frame has an instance image, "
                 "else valid");
    c.param_int("min_points", 50, "a frame with fewer usable points gives no segment (counted in the report)").min(1);
  }

  void configure(const Params& p) override {
    const std::string s = p.string("source");
    source_ = s == "labels" ? Source::Labels : s == "valid" ? Source::Valid : Source::Auto;
    min_points_ = std::size_t(p.integer("min_points"));
  }

  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const Frame& frame = frame_input(ctx);
    const CloudView view(frame);
    log_.count_frame(ctx);
    const std::vector<std::uint16_t>& labels = frame.instance_labels;
    const bool use_labels = source_ == Source::Labels || (source_ == Source::Auto && !labels.empty());
    if (use_labels && labels.size() != view.size)
      throw data_error(labels.empty() ? std::string("the frame has no instance image (source: labels)")
                                      : "the frame's instance image has " + std::to_string(labels.size()) +
                                            " pixels but its cloud " + std::to_string(view.size) + " points")
          .node(ctx.node())
          .param("source")
          .sample(ctx.sample().id);

    Segment seg;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < view.size; ++i) {
      if ((use_labels && labels[i] == 0) || !view.valid(i)) continue;
      seg.indices.push_back(int(i));
      sum += view.points[i].getVector3fMap().cast<double>();
      if (view.organized) {
        const int u = int(i % std::size_t(view.width)), v = int(i / std::size_t(view.width));
        if (seg.bbox.empty()) seg.bbox = BoundingBox{u, v, u, v};
        seg.bbox.x0 = std::min(seg.bbox.x0, u), seg.bbox.x1 = std::max(seg.bbox.x1, u);
        seg.bbox.y0 = std::min(seg.bbox.y0, v), seg.bbox.y1 = std::max(seg.bbox.y1, v);
      }
    }
    Segments out;
    if (seg.indices.size() < min_points_) {
      log_.count(ctx, "too_few_points");
      log_.add(ctx, std::string("fewer than min_points usable ") + (use_labels ? "labelled" : "valid") +
                        " points: no segment");
    } else {
      seg.centroid = (sum / double(seg.indices.size())).cast<float>();
      out.push_back(std::move(seg));
      log_.count(ctx, "segments");
    }
    ctx.out<Segments>("segments", std::move(out));
    watch.emit(ctx);
  }

  void reset() override { log_.clear(); }
  void add_to_report(const SampleInfo& sample, const Json& share) override { log_.absorb(sample, share); }

  // {"frames", "warnings", "segments", "too_few_points"}
  Json report() override {
    Json r = log_.report();
    r["segments"] = log_.counter("segments");
    r["too_few_points"] = log_.counter("too_few_points");
    return r;
  }

 private:
  enum class Source { Auto, Labels, Valid };
  Source source_ = Source::Auto;
  std::size_t min_points_ = 50;
  WarningLog log_;
};

}  // namespace

void register_mask(Registry& r) { r.node<MaskNode>("segmentation.mask"); }

}  // namespace homesight::seg
