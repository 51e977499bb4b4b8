// eval.recognition — recognition measures over a run (thesis §3.5, §6.4.2; docs/eval.md): each
// candidate is matched to ground truth through the frame's instance image, its answer is the
// labels of the classifier's best scores; for multi-view runs also the map objects.
#include <algorithm>
#include <map>
#include <mutex>

#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/types/detection.h"
#include "homesight/types/semantic_map.h"
#include "algorithms/recognition_metrics.h"
#include "homesight/registry.h"

namespace homesight::eval {
namespace {

class RecognitionEval : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Recognition measures over the run's candidates (thesis §3.5, §6.4.2; keys in docs/eval.md): a candidate's "
        "true object is the majority instance of its pixels (background when that is 0), its answer the labels of "
        "its best score (several = a tie, none = unknown). results.json: candidates, views, background, recall, "
        "strict_recall, ties, avg_labels, unknown, micro.{precision,recall}, macro.{precision,recall}, objects, "
        "object_recall, pr_area, counts, per_label, per_object, confusion, pr_curve, label_set; with a map wired also "
        "correct_objects, map_objects, map_precision, true_objects, map_recall and map (per map object).");
    c.input<Frame>("frame", "the frame, with its instance image (ground truth)");
    c.input<Segments>("segments", "the candidates (full-resolution indices into the frame)");
    c.input<ScoresList>("scores", "one score vector per candidate, from a classifier or a fusion node");
    c.input<SemanticMap>("map", "multi-view runs: the map after this frame (multiview.position / .sectors)").optional();
    c.input<Detections>("detections",
                        "multi-view runs: the same node's detections, which link candidates to map "
                        "objects")
        .optional();
    c.param_bool("count_background", false,
                 "answers given to background candidates count as false positives (precision, confusion, PR curve); "
                 "off: only candidates that show an object are evaluated");
    c.param_enum("confidence", "max_score", {"max_score", "confidence"},
                 "what the PR curve thresholds: the highest score of the vector, or the classifier's own confidence "
                 "field");
  }
  void configure(const Params& p) override {
    options_.count_background = p.flag("count_background");
    use_confidence_field_ = p.string("confidence") == "confidence";
  }
  void reset() override {
    std::lock_guard<std::mutex> lock(mutex_);
    views_.clear();
    label_set_.clear();
    maps_.clear();
    votes_.clear();
  }
  void process(ProcessContext& ctx) override {
    const Frame& frame = ctx.in<Frame>("frame");
    const Segments& segs = ctx.in<Segments>("segments");
    const ScoresList& scores = ctx.in<ScoresList>("scores");
    if (scores.size() != segs.size())
      throw data_error("got " + std::to_string(scores.size()) + " score vectors for " + std::to_string(segs.size()) +
                       " segments")
          .port("scores");
    std::vector<int> truth_id(segs.size());
    std::vector<std::pair<std::pair<std::size_t, std::size_t>, RecognitionView>> views;
    std::vector<std::string> labels;
    for (std::size_t k = 0; k < segs.size(); ++k) {
      RecognitionView v;
      truth_id[k] = majority_object(frame, segs[k]);
      if (truth_id[k] >= 0) v.truth = object_name(truth_id[k], frame, ctx.sample().meta);
      v.answer = scores[k].best();
      const float top = scores[k].values.size() ? scores[k].values.maxCoeff() : 0.0f;
      v.confidence = double(use_confidence_field_ ? scores[k].confidence : top);
      for (const auto& l : scores[k].labels)
        if (std::find(labels.begin(), labels.end(), l) == labels.end()) labels.push_back(l);
      views.push_back({{ctx.sample().index, k}, std::move(v)});
    }

    // Multi-view: which map object each candidate joined (the detection carries its position).
    std::vector<std::pair<int, std::string>> joined;  // object id, true label
    std::string seq = ctx.sample().sequence.empty() ? "sequence" : ctx.sample().sequence;
    const bool has_map = ctx.has("map");
    if (has_map) {
      if (!ctx.has("detections"))
        throw config_error(
            "input 'map' needs 'detections' from the same multiview node (they link candidates to map "
            "objects)")
            .port("detections");
      const SemanticMap& map = ctx.in<SemanticMap>("map");
      const Detections& dets = ctx.in<Detections>("detections");
      for (const Detection& d : dets) {
        if (d.segment < 0 || std::size_t(d.segment) >= segs.size()) continue;
        int id = -1;
        double best = 1e300;
        for (const MapObject& o : map.objects) {
          const double dist = (o.position - d.position).squaredNorm();
          if (dist < best) best = dist, id = o.id;
        }
        if (id >= 0) joined.emplace_back(id, views[std::size_t(d.segment)].second.truth);
      }
    }

    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& v : views) views_.push_back(std::move(v));
    for (const auto& l : labels)
      if (std::find(label_set_.begin(), label_set_.end(), l) == label_set_.end()) label_set_.push_back(l);
    if (has_map) {
      auto& latest = maps_[seq];
      if (!latest.second || latest.first <= ctx.sample().index)
        latest = {ctx.sample().index, std::make_shared<SemanticMap>(ctx.in<SemanticMap>("map"))};
      for (const auto& [id, truth] : joined) ++votes_[{seq, id}][truth];
    }
  }
  Json report() override {
    std::lock_guard<std::mutex> lock(mutex_);
    auto sorted = views_;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<RecognitionView> views;
    for (auto& v : sorted) views.push_back(v.second);
    // The label set in a fixed order, whatever order threads delivered the samples in.
    std::vector<std::string> labels = label_set_;
    std::sort(labels.begin(), labels.end());
    Json j = recognition_measures(views, labels, options_);
    j["label_set"] = labels;
    if (!maps_.empty()) {
      std::vector<MapObjectTruth> objects;
      for (const auto& [seq, latest] : maps_)
        for (const MapObject& o : latest.second->objects) {
          MapObjectTruth t;
          t.sequence = seq;
          t.id = o.id;
          t.label = o.label;
          auto it = votes_.find({seq, o.id});
          if (it != votes_.end()) t.truth_votes = it->second;
          objects.push_back(std::move(t));
        }
      Json m = map_measures(objects);
      for (auto it = m.begin(); it != m.end(); ++it) j[it.key() == "objects" ? "map" : it.key()] = it.value();
    }
    return j;
  }

 private:
  RecognitionOptions options_;
  bool use_confidence_field_ = false;
  std::mutex mutex_;
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, RecognitionView>> views_;  // (sample, segment)
  std::vector<std::string> label_set_;
  std::map<std::string, std::pair<std::size_t, std::shared_ptr<SemanticMap>>> maps_;  // sequence → latest map
  std::map<std::pair<std::string, int>, std::map<std::string, std::size_t>> votes_;   // (sequence, object) → truths
};

}  // namespace

void register_recognition_eval(Registry& r) { r.node<RecognitionEval>("eval.recognition"); }

}  // namespace homesight::eval
