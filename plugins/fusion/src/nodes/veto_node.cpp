// fusion.veto — one classifier answers, the others may only veto: a label survives when every
// other input gives it a score above zero (or does not know it). For a strong feature whose
// rare mistakes a weak one can still see (shape answers; colour says "not that colour").
#include <algorithm>
#include <atomic>

#include "algorithms/score_math.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/node_support.h"

namespace homesight::fusion {
namespace {

class Veto : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "The first `scores` input answers; each further input vetoes: the first input's score of a label "
        "becomes 0 when a vetoing input has that label and scores it 0 (classifiers.knn with scoring: "
        "nearest_labels scores only its nearest labels). A label a vetoing input does not know is not vetoed. "
        "results.json: samples, segments, decided, ties, unknown, vetoed (answers removed).");
    c.input<ScoresList>("scores", "the answering classifier first, then the vetoing ones, all of the same segments")
        .multiple();
    c.output<ScoresList>("scores", "the first input's scores with the vetoed labels at 0");
  }
  void process(ProcessContext& ctx) override {
    const auto in = score_inputs(ctx, "scores");
    const std::size_t n = common_size(in, ctx.node(), "scores", ctx.sample().id);
    std::size_t vetoed = 0;
    ScoresList out = fuse_segments(in, n, [&](const std::vector<const Scores*>& s) {
      Scores r = *s[0];
      bool removed = false;
      for (Eigen::Index l = 0; l < r.values.size(); ++l) {
        if (!(r.values[l] > 0.0f)) continue;
        for (std::size_t i = 1; i < s.size(); ++i) {
          const auto& labels = s[i]->labels;
          const auto it = std::find(labels.begin(), labels.end(), r.labels[std::size_t(l)]);
          if (it != labels.end() && !(s[i]->values[it - labels.begin()] > 0.0f)) {
            r.values[l] = 0.0f;
            removed = true;
            break;
          }
        }
      }
      if (removed) vetoed += 1;
      r.confidence = r.values.size() && r.values.maxCoeff() > 0.0f ? r.values.maxCoeff() : 0.0f;
      return r;
    });
    DecisionCounts::count(ctx, out);
    ctx.report()["vetoed"] = vetoed;
    ctx.out("scores", std::move(out));
  }
  void reset() override {
    counts_.reset();
    vetoed_ = 0;
  }
  void add_to_report(const SampleInfo&, const Json& share) override {
    counts_.absorb(share);
    vetoed_ += share.value("vetoed", std::size_t(0));
  }
  Json report() override {
    Json j = counts_.json();
    j["vetoed"] = vetoed_.load();
    return j;
  }

 private:
  DecisionCounts counts_;
  std::atomic<std::size_t> vetoed_{0};
};

}  // namespace

void register_veto(Registry& r) { r.node<Veto>("fusion.veto"); }

}  // namespace homesight::fusion
