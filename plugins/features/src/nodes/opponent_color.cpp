// features.opponent_color: a 2-D histogram of the opponent colour axes (thesis §2.3, §6.3.1).
#include <algorithm>

#include "homesight/registry.h"
#include "nodes/feature_node.h"

namespace homesight::features {
namespace {

// Opponent colours (thesis eq. 2.5–2.6): RG = R − G and YB = R + G − 2B, each clipped to
// [−256, 255] and quantised into `bins` equal intervals of [−256, 256). Both are differences of
// channels, so adding the same offset to R, G and B leaves them unchanged.
class OpponentColor : public FeatureNode {
 public:
  OpponentColor() : FeatureNode(false) {}

  static void declare(Contract& c) {
    c.doc(
        "Opponent-colour histogram (thesis §2.3, eq. 2.5–2.6, §6.3.1): RG = R − G and YB = R + G − 2B per point, "
        "clipped to [−256, 255], in a bins × bins histogram. Layout {RG, YB}.");
    declare_ports(c, false);
    c.param_int("bins", 16, "bins for each of RG and YB (thesis §6.3.1 uses 8 and 16)").range(1, 512);
    declare_spreading(c);
  }

  void configure(const Params& p) override {
    bins_ = static_cast<int>(p.integer("bins"));
    configure_spreading(p);
  }

  Histogram compute(const SegmentView& s) const override {
    Histogram h;
    h.feature = "opponent_color";
    h.layout = {bins_, bins_};
    h.bins = Eigen::VectorXf::Zero(bins_ * bins_);
    const auto& cloud = *s.frame.cloud;
    HistogramSpreading::Positions pos(static_cast<Eigen::Index>(s.points.size()), 2);
    const float scale = static_cast<float>(bins_) / 512.0f;
    Eigen::Index row = 0;
    for (int i : s.points) {
      const auto& p = cloud[static_cast<std::size_t>(i)];
      const int r = p.r, g = p.g, b = p.b;
      const int rg = std::clamp(r - g, -256, 255);
      const int yb = std::clamp(r + g - 2 * b, -256, 255);
      pos(row, 0) = static_cast<float>(rg + 256) * scale;
      pos(row, 1) = static_cast<float>(yb + 256) * scale;
      ++row;
    }
    spreading().accumulate(BinGrid{h.layout, {}}, pos, Eigen::VectorXf(), h.bins);
    normalise_l1(h.bins);
    return h;
  }

 private:
  int bins_ = 16;
};

}  // namespace

void register_opponent_color(Registry& r) { r.node<OpponentColor>("features.opponent_color"); }

}  // namespace homesight::features
