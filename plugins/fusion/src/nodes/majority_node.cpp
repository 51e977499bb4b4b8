// fusion.majority — thesis §6.3.3, figure 6-4: majority vote of the per-feature 0/1 answers.
#include "algorithms/multimodal.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/node_support.h"

namespace homesight::fusion {
namespace {

class Majority : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Majority vote of per-feature classifier answers (thesis §6.3.3, figure 6-4): each wired ScoresList "
        "(one per feature, e.g. one classifiers.knn per feature) votes, per segment, for every label it scores "
        ">= vote_threshold; a label is kept when strictly more than half of the inputs vote for it. The fused "
        "vector (union of the input labels, first-appearance order) is 1 for kept labels and 0 elsewhere: "
        "several 1s = a tie, none = unknown; confidence = the kept labels' share of the votes. results.json: "
        "samples, segments, decided, ties, unknown.");
    c.input<ScoresList>("scores", "one ScoresList per feature, all of the same segments (in segment order)").multiple();
    c.output<ScoresList>("scores", "the fused 0/1 vector per segment");
    c.param_float("vote_threshold", 0.5, "an input votes for a label it scores at least this (0/1 knn answers: 0.5)")
        .range(0.0, 1.0);
    c.param_enum("vote", "threshold", {"threshold", "best"},
                 "threshold: every label scored >= vote_threshold gets the input's vote (the thesis' 0/1 answers); "
                 "best: only the input's top-scoring label(s), if above 0 (graded answers such as classifiers.knn "
                 "scoring: margin)");
  }
  void configure(const Params& p) override {
    threshold_ = float(p.number("vote_threshold"));
    vote_best_ = p.string("vote") == "best";
  }
  void process(ProcessContext& ctx) override {
    const auto in = score_inputs(ctx, "scores");
    const std::size_t n = common_size(in, ctx.node(), "scores", ctx.sample().id);
    ScoresList out = fuse_segments(
        in, n, [&](const std::vector<const Scores*>& s) { return majority_vote(s, threshold_, vote_best_); });
    DecisionCounts::count(ctx, out);
    ctx.out("scores", std::move(out));
  }
  void reset() override { counts_.reset(); }
  void add_to_report(const SampleInfo&, const Json& share) override { counts_.absorb(share); }
  Json report() override { return counts_.json(); }

 private:
  float threshold_ = 0.5f;
  bool vote_best_ = false;
  DecisionCounts counts_;
};

}  // namespace

void register_majority(Registry& r) { r.node<Majority>("fusion.majority"); }

}  // namespace homesight::fusion
