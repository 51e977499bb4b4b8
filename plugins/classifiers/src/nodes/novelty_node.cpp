// classifiers.novelty: is a view worth learning? (thesis §7.6.2)
#include <atomic>

#include "homesight/node.h"
#include "homesight/registry.h"
#include "homesight/types/scores.h"

namespace homesight::classifiers {
namespace {

constexpr const char* kType = "classifiers.novelty";

// A view is new to the nearest-neighbour classifiers when it lies farther than every known
// model's threshold — their answer is all zeros. With several features, `rule` says whether all
// of them (the default: nothing recognises it) or any of them must find it new.
class NoveltyNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Novelty for incremental learning (thesis §7.6.2): per segment, 1 when the view lies farther than every "
        "known model's threshold of the connected classifiers.knn outputs (all-zero scores), i.e. worth learning "
        "as a new object or view; else 0. Output label: 'novel'.");
    c.input<ScoresList>("scores", "classifiers.knn answers, one list per feature").multiple();
    c.output<ScoresList>("novelty", "per segment: {novel: 1} when worth learning, {novel: 0} otherwise");
    c.param_enum("rule", "all", {"all", "any"},
                 "all: novel when no connected feature recognises the view; any: when at least one does not");
  }

  void configure(const Params& p) override { all_ = p.string("rule") == "all"; }

  void process(ProcessContext& ctx) override {
    const auto& inputs = ctx.inputs("scores");
    if (inputs.empty()) throw config_error("no scores connected").node(ctx.node()).port("scores");
    const std::size_t segments = inputs.front().get<ScoresList>().size();
    for (const auto& v : inputs)
      if (v.get<ScoresList>().size() != segments)
        throw data_error("the connected classifiers answer for " + std::to_string(segments) + " and " +
                         std::to_string(v.get<ScoresList>().size()) + " segments")
            .node(ctx.node())
            .port("scores")
            .sample(ctx.sample().id);
    ScoresList out;
    std::size_t novel_views = 0;
    for (std::size_t k = 0; k < segments; ++k) {
      std::size_t unknown = 0;
      for (const auto& v : inputs) {
        const Scores& s = v.get<ScoresList>()[k];
        unknown += s.values.size() == 0 || s.values.maxCoeff() <= 0.0f;
      }
      const bool novel = all_ ? unknown == inputs.size() : unknown > 0;
      Scores s;
      s.labels = {"novel"};
      s.values = Eigen::VectorXf::Constant(1, novel ? 1.0f : 0.0f);
      s.confidence = s.values[0];
      novel_views += novel;
      out.push_back(std::move(s));
    }
    // Counted from the report share, so views whose scores came from the cache count too.
    ctx.report() = {{"views", segments}, {"novel", novel_views}};
    ctx.out("novelty", std::move(out));
  }

  void reset() override {
    views_ = 0;
    novel_ = 0;
  }
  void add_to_report(const SampleInfo&, const Json& share) override {
    views_ += share.value("views", std::size_t(0));
    novel_ += share.value("novel", std::size_t(0));
  }

  Json report() override { return {{"views", views_.load()}, {"novel", novel_.load()}}; }

 private:
  bool all_ = true;
  std::atomic<std::size_t> views_{0}, novel_{0};
};

}  // namespace

void register_novelty(Registry& r) { r.node<NoveltyNode>(kType); }

}  // namespace homesight::classifiers
