// features.transformed_rgb: per-channel normalised colour histograms (thesis §5.3.3).
#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>

#include "homesight/registry.h"
#include "nodes/feature_node.h"

namespace homesight::features {
namespace {

// Transformed RGB (thesis §5.3.3; van de Sande et al. 2010): each channel x becomes
// (x − μ)/σ with the channel's mean and standard deviation over the segment, clipped to
// [−3, 3] and quantised into `bins`; the three channel histograms are concatenated. Scaling and
// offsetting a channel leaves its normalised values unchanged. A channel with σ = 0 puts every
// point at 0.
class TransformedRgb : public FeatureNode {
 public:
  TransformedRgb() : FeatureNode(false) {}

  static void declare(Contract& c) {
    c.doc(
        "Transformed-RGB histogram (thesis §5.3.3): per channel (x − mean)/std over the segment, clipped to ±3, "
        "one histogram of `bins` per channel, concatenated R, G, B. Layout {3, bins} (three 1-D blocks: spreading "
        "acts within each channel).");
    declare_ports(c, false);
    c.param_int("bins", 16, "bins per channel (thesis §5.3.3 compares 8, 16 and 32)").range(1, 1024);
    declare_spreading(c);
  }

  void configure(const Params& p) override {
    bins_ = static_cast<int>(p.integer("bins"));
    configure_spreading(p);
  }

  Histogram compute(const SegmentView& s) const override {
    Histogram h;
    h.feature = "transformed_rgb";
    h.layout = {3, bins_};
    h.bins = Eigen::VectorXf::Zero(3 * bins_);
    const auto& cloud = *s.frame.cloud;
    const auto n = static_cast<double>(s.points.size());
    if (n > 0) {
      // A channel takes 256 values: the points are counted per value, and each value is
      // normalised and binned once, with its count as weight (for no spreading, exactly what
      // binning every point gives). Sums of counted integers are exact, so the mean is the
      // per-point mean's double.
      std::array<std::array<std::uint32_t, 256>, 3> count{};
      for (int i : s.points) {
        const auto& p = cloud[static_cast<std::size_t>(i)];
        ++count[0][p.r], ++count[1][p.g], ++count[2][p.b];
      }
      const BinGrid grid{{bins_}, {}};
      HistogramSpreading::Positions pos(256, 1);
      Eigen::VectorXf weight(256);
      const double to_bins = static_cast<double>(bins_) / 6.0;
      for (int c = 0; c < 3; ++c) {
        const auto& k = count[static_cast<std::size_t>(c)];
        double sum = 0.0;
        for (int v = 0; v < 256; ++v) sum += double(v) * double(k[std::size_t(v)]);
        const double mean = sum / n;
        double squares = 0.0;
        for (int v = 0; v < 256; ++v) squares += double(k[std::size_t(v)]) * (double(v) - mean) * (double(v) - mean);
        const double sd = std::sqrt(squares / n);
        Eigen::Index rows = 0;
        for (int v = 0; v < 256; ++v) {
          if (k[std::size_t(v)] == 0) continue;
          const double x = sd > 0 ? std::clamp((double(v) - mean) / sd, -3.0, 3.0) : 0.0;
          pos(rows, 0) = static_cast<float>((x + 3.0) * to_bins);
          weight[rows] = static_cast<float>(k[std::size_t(v)]);
          ++rows;
        }
        spreading().accumulate(grid, pos.topRows(rows), weight.head(rows), h.bins.segment(c * bins_, bins_));
      }
    }
    normalise_l1(h.bins);
    return h;
  }

 private:
  int bins_ = 16;
};

}  // namespace

void register_transformed_rgb(Registry& r) { r.node<TransformedRgb>("features.transformed_rgb"); }

}  // namespace homesight::features
