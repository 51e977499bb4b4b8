// Step 1, a stateless node: ladder.hue_histogram, one hue histogram per segment.
#include <algorithm>
#include <cmath>

#include "homesight/node.h"
#include "homesight/registry.h"
#include "homesight/types/frame.h"
#include "homesight/types/histogram.h"
#include "homesight/types/segment.h"

namespace ladder {
namespace {

using namespace homesight;

class HueHistogram : public Node {
 public:
  // The contract: ports, parameters, behaviour. Validation and `homesight inspect` read it.
  static void declare(Contract& c) {
    c.doc("Hue histogram of each segment's saturated points, L1-normalised (uniform when none is saturated)");
    c.input<Frame>("frame", "the frame whose points the segments index");
    c.input<Segments>("segments", "the candidates");
    c.output<Histograms>("histograms", "one hue histogram per segment, in segment order");
    c.param_int("bins", 16, "hue bins over the colour circle").range(2, 360);
    c.param_float("min_saturation", 0.2, "points less saturated than this (grey, white, black) are left out")
        .range(0.0, 1.0);
  }
  // Parameters arrive validated (type, range) and complete (defaults filled in).
  void configure(const Params& p) override {
    bins_ = static_cast<int>(p.integer("bins"));
    min_saturation_ = static_cast<float>(p.number("min_saturation"));
  }
  // Reentrant (the default): several samples may be here at once, so only locals change.
  void process(ProcessContext& ctx) override {
    const Frame& frame = ctx.in<Frame>("frame");
    const Segments& segments = ctx.in<Segments>("segments");
    if (!frame.cloud) throw data_error("the frame has no cloud").port("frame");
    Histograms out;
    out.reserve(segments.size());
    for (const Segment& s : segments) {
      Histogram h;
      h.layout = {bins_};
      h.feature = "hue";
      h.bins = Eigen::VectorXf::Zero(bins_);
      for (int i : s.indices) {
        if (i < 0 || std::size_t(i) >= frame.cloud->size()) throw data_error("segment index out of the frame");
        const auto& pt = (*frame.cloud)[std::size_t(i)];
        const float hue = hue_degrees(pt.r, pt.g, pt.b);
        if (hue >= 0) h.bins[std::min(bins_ - 1, static_cast<int>(hue / 360.0f * float(bins_)))] += 1.0f;
      }
      const float sum = h.bins.sum();
      if (sum > 0)
        h.bins /= sum;
      else
        h.bins.setConstant(1.0f / float(bins_));
      out.push_back(std::move(h));
    }
    ctx.out("histograms", std::move(out));
  }

 private:
  // Hue in [0, 360), or -1 for a point too grey to have one.
  float hue_degrees(float r, float g, float b) const {
    const float mx = std::max({r, g, b}), mn = std::min({r, g, b});
    if (mx <= 0 || (mx - mn) / mx < min_saturation_) return -1;
    const float d = mx - mn;
    float h = mx == r ? (g - b) / d : mx == g ? 2.0f + (b - r) / d : 4.0f + (r - g) / d;
    h *= 60.0f;
    if (h < 0) h += 360.0f;
    return h >= 360.0f ? 0.0f : h;
  }

  int bins_ = 16;
  float min_saturation_ = 0.2f;
};

}  // namespace

void register_step1(Registry& r) { r.node<HueHistogram>("ladder.hue_histogram"); }

}  // namespace ladder
