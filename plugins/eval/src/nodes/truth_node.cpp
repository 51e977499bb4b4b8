// eval.truth — the ground truth of each candidate as a classifier's answer: an oracle for upper
// bounds (what fusion or the map would do with perfect views) and a tap for diagnostics.
#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/types/frame.h"
#include "homesight/types/scores.h"
#include "homesight/types/segment.h"
#include "algorithms/recognition_metrics.h"
#include "homesight/registry.h"

namespace homesight::eval {
namespace {

class TruthNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Ground truth as scores: per candidate, 1 for its true object (the majority instance of its pixels, as "
        "eval.recognition counts it), or 1 for `background_label` when the majority is background; confidence = "
        "the fraction of the candidate's pixels that belong to that object.");
    c.input<Frame>("frame", "the frame, with its instance image");
    c.input<Segments>("segments", "the candidates");
    c.output<ScoresList>("scores", "one Scores per candidate with a single label scoring 1");
    c.param_string("background_label", "background", "the label of candidates whose majority is background");
  }
  void configure(const Params& p) override { background_ = p.string("background_label"); }
  void process(ProcessContext& ctx) override {
    const Frame& frame = ctx.in<Frame>("frame");
    const Segments& segs = ctx.in<Segments>("segments");
    ScoresList out;
    out.reserve(segs.size());
    for (const Segment& s : segs) {
      const int id = majority_object(frame, s);
      Scores sc;
      sc.labels = {id >= 0 ? object_name(id, frame, ctx.sample().meta) : background_};
      sc.values = Eigen::VectorXf::Ones(1);
      std::size_t own = 0;
      for (int i : s.indices)
        own += !frame.instance_labels.empty() && frame.instance_labels[std::size_t(i)] == (id >= 0 ? id + 1 : 0);
      sc.confidence = s.indices.empty() ? 0.0f : float(double(own) / double(s.indices.size()));
      out.push_back(std::move(sc));
    }
    ctx.out("scores", std::move(out));
  }

 private:
  std::string background_;
};

}  // namespace

void register_truth(Registry& r) { r.node<TruthNode>("eval.truth"); }

}  // namespace homesight::eval
