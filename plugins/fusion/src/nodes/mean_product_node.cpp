// fusion.mean and fusion.product — real-valued score fusion (network softmax, or a network and a
// nearest-neighbour vote combined), with optional per-input weights.
#include "algorithms/multimodal.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/node_support.h"

namespace homesight::fusion {
namespace {

class WeightedFusion : public Node {
 public:
  static void declare_common(Contract& c) {
    c.input<ScoresList>("scores", "one ScoresList per classifier, all of the same segments").multiple();
    c.output<ScoresList>("scores", "the fused scores per segment (union of the input labels)");
    c.param_list("weights", Json::array(), "one weight per wired input, in wiring order; [] = all 1").min(0.0);
  }
  void configure(const Params& p) override { weights_ = p.numbers("weights"); }
  void process(ProcessContext& ctx) override {
    const auto in = score_inputs(ctx, "scores");
    if (!weights_.empty() && weights_.size() != in.size())
      throw config_error("parameter 'weights' has " + std::to_string(weights_.size()) + " entries but " +
                         std::to_string(in.size()) + " scores inputs are wired")
          .node(ctx.node())
          .param("weights");
    const std::size_t n = common_size(in, ctx.node(), "scores", ctx.sample().id);
    ScoresList out = fuse_segments(in, n, [&](const std::vector<const Scores*>& s) { return combine(s); });
    DecisionCounts::count(ctx, out);
    ctx.out("scores", std::move(out));
  }
  void reset() override { counts_.reset(); }
  void add_to_report(const SampleInfo&, const Json& share) override { counts_.absorb(share); }
  Json report() override {
    Json j{{"weights", weights_}};
    j.update(counts_.json());
    return j;
  }

 protected:
  virtual Scores combine(const std::vector<const Scores*>& s) const = 0;
  std::vector<double> weights_;
  DecisionCounts counts_;
};

class Mean : public WeightedFusion {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Weighted mean of real-valued scores: sum_i w_i s_i / sum_i w_i per label, on the union of the input "
        "labels (a label an input lacks scores 0 there). For averaging softmax outputs, or a network's softmax "
        "with a nearest-neighbour 0/1 vote. confidence = the largest fused score. results.json: weights, samples, "
        "segments, decided, ties, unknown.");
    declare_common(c);
  }

 protected:
  Scores combine(const std::vector<const Scores*>& s) const override { return weighted_mean(s, weights_); }
};

class Product : public WeightedFusion {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Weighted product of real-valued scores, prod_i max(s_i, epsilon)^w_i per label, renormalised to sum 1 "
        "(naive-Bayes combination of independent classifiers). epsilon keeps a 0 of one classifier (a "
        "nearest-neighbour vote against a label) from vetoing the others outright; when no input scores "
        "anything above epsilon the result is all 0 (unknown). results.json: weights, samples, segments, "
        "decided, ties, unknown.");
    declare_common(c);
    c.param_float("epsilon", 1e-3, "scores below this count as this in the product").range(1e-12, 1.0);
  }
  void configure(const Params& p) override {
    WeightedFusion::configure(p);
    epsilon_ = p.number("epsilon");
  }

 protected:
  Scores combine(const std::vector<const Scores*>& s) const override { return weighted_product(s, weights_, epsilon_); }

 private:
  double epsilon_ = 1e-3;
};

}  // namespace

void register_mean_product(Registry& r) {
  r.node<Mean>("fusion.mean");
  r.node<Product>("fusion.product");
}

}  // namespace homesight::fusion
