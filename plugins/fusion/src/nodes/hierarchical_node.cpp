// fusion.hierarchical — thesis §7.5 (proposed, never built there): features in a tree by invariance.
#include "algorithms/multimodal.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/node_support.h"

namespace homesight::fusion {
namespace {

class Hierarchical : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Hierarchical fusion of per-feature answers (thesis §7.5, proposed there): the features form a tree by "
        "their invariances, e.g. a colour branch where opponent_color may only confirm what transformed_rgb "
        "answers and a shape branch with sprh, and the branches vote by majority, so two colour features that "
        "agree count as one colour opinion against shape. Leaves are the names in `features` (one per wired "
        "input, in wiring order); a leaf supports every label it scores >= vote_threshold. Branch rules: "
        "majority (kept when strictly more than half of the children support it; support = the children's "
        "mean) and confirm (the first child answers; the others only scale its support by (1 + confirming) / "
        "(1 + others) and can never add a label). The output per segment is each label's support at the "
        "root: the maximum is the answer, equal maxima a tie, all zero unknown. results.json: the tree, the "
        "features it ignores, samples, segments, decided, ties, unknown.");
    c.input<ScoresList>("scores", "one ScoresList per feature, in the order of `features`").multiple();
    c.output<ScoresList>("scores", "each label's support at the root, per segment");
    c.param_list("features", Json::array(),
                 "the name of each wired scores input, in wiring order (e.g. "
                 "[transformed_rgb, opponent_color, sprh]); the tree refers to these names");
    c.param_list("tree", Json::array(),
                 "the branches under the root: each a feature name or {name: colour, rule: majority|confirm, "
                 "children: [...]} (nested freely), e.g. [{name: colour, rule: confirm, children: [transformed_rgb, "
                 "opponent_color]}, {name: shape, children: [sprh]}]; empty = every feature is its own branch "
                 "(plain majority)");
    c.param_enum("rule", "majority", {"majority", "confirm"}, "how the root combines the branches (§7.5: majority)");
    c.param_float("vote_threshold", 0.5, "a leaf supports a label its feature scores at least this (0/1 knn: 0.5)")
        .range(0.0, 1.0);
  }
  void configure(const Params& p) override {
    threshold_ = float(p.number("vote_threshold"));
    features_ = p.strings("features");
    Json tree = p.json("tree");
    if (tree.empty())
      for (const auto& f : features_) tree.push_back(f);
    tree_ = FusionTree::parse(tree, features_, p.string("rule"), p.node());
  }
  void process(ProcessContext& ctx) override {
    const auto in = score_inputs(ctx, "scores");
    if (in.size() != features_.size())
      throw config_error(std::to_string(in.size()) + " scores inputs are wired but parameter 'features' names " +
                         std::to_string(features_.size()) + " (" + Json(features_).dump() + "): name each input")
          .node(ctx.node())
          .param("features");
    const std::size_t n = common_size(in, ctx.node(), "scores", ctx.sample().id);
    ScoresList out =
        fuse_segments(in, n, [&](const std::vector<const Scores*>& s) { return tree_.fuse(s, threshold_); });
    DecisionCounts::count(ctx, out);
    ctx.out("scores", std::move(out));
  }
  void reset() override { counts_.reset(); }
  void add_to_report(const SampleInfo&, const Json& share) override { counts_.absorb(share); }
  Json report() override {
    Json j{{"tree", tree_.describe()}, {"unused_features", tree_.unused()}};
    j.update(counts_.json());
    return j;
  }

 private:
  float threshold_ = 0.5f;
  std::vector<std::string> features_;
  FusionTree tree_;
  DecisionCounts counts_;
};

}  // namespace

void register_hierarchical(Registry& r) { r.node<Hierarchical>("fusion.hierarchical"); }

}  // namespace homesight::fusion
