// features.hue_saturation: a hue histogram weighted by saturation (thesis §2.3, §5.3.2).
#include <algorithm>

#include "homesight/registry.h"
#include "nodes/feature_node.h"

namespace homesight::features {
namespace {

// HSV hue (thesis eq. 2.2) in [0, 6): with M = max(R, G, B), m = min, C = M − m,
// H = ((G − B)/C) mod 6 if M = R, (B − R)/C + 2 if M = G, (R − G)/C + 4 if M = B; saturation
// S = C / M. Each point adds S to its hue bin (§5.3.2), so grey points (C = 0, hue undefined)
// add nothing. Scaling R, G and B by the same factor changes neither H nor S.
inline bool hue_and_saturation(int r, int g, int b, float& hue, float& sat) {
  const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
  const int c = mx - mn;
  if (c == 0) return false;
  const float fc = static_cast<float>(c);
  if (mx == r)
    hue = static_cast<float>(g - b) / fc + (g < b ? 6.0f : 0.0f);
  else if (mx == g)
    hue = static_cast<float>(b - r) / fc + 2.0f;
  else
    hue = static_cast<float>(r - g) / fc + 4.0f;
  sat = fc / static_cast<float>(mx);
  return true;
}

class HueSaturation : public FeatureNode {
 public:
  HueSaturation() : FeatureNode(false) {}

  static void declare(Contract& c) {
    c.doc(
        "Hue histogram weighted by saturation (thesis §2.3 eq. 2.2, §5.3.2): HSV hue in [0, 6) quantised into "
        "`bins`, each point weighted by its saturation. Layout {hue}; hue is circular.");
    declare_ports(c, false);
    c.param_int("bins", 16, "hue bins (thesis §5.3.2)").range(1, 1024);
    declare_spreading(c);
  }

  void configure(const Params& p) override {
    bins_ = static_cast<int>(p.integer("bins"));
    configure_spreading(p);
  }

  Histogram compute(const SegmentView& s) const override {
    Histogram h;
    h.feature = "hue_saturation";
    h.layout = {bins_};
    h.bins = Eigen::VectorXf::Zero(bins_);
    const auto& cloud = *s.frame.cloud;
    HistogramSpreading::Positions pos(static_cast<Eigen::Index>(s.points.size()), 1);
    Eigen::VectorXf weight(static_cast<Eigen::Index>(s.points.size()));
    Eigen::Index row = 0;
    const float to_bins = static_cast<float>(bins_) / 6.0f;
    for (int i : s.points) {
      const auto& p = cloud[static_cast<std::size_t>(i)];
      float hue = 0, sat = 0;
      if (!hue_and_saturation(p.r, p.g, p.b, hue, sat)) continue;
      pos(row, 0) = hue * to_bins;
      weight[row] = sat;
      ++row;
    }
    spreading().accumulate(BinGrid{h.layout, {true}}, pos.topRows(row), weight.head(row), h.bins);
    normalise_l1(h.bins);
    return h;
  }

 private:
  int bins_ = 16;
};

}  // namespace

void register_hue_saturation(Registry& r) { r.node<HueSaturation>("features.hue_saturation"); }

}  // namespace homesight::features
