// classifiers.knn: the nearest-neighbour classifier with physically guided model selection
// (thesis §6.2–6.3) and incremental learning (§7.6.2).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "algorithms/bounded_search.h"
#include "homesight/registry.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"
#include "algorithms/model_selection.h"
#include "algorithms/model_store.h"
#include "algorithms/parallel.h"
#include "algorithms/training_view.h"

namespace homesight::classifiers {
namespace {

constexpr const char* kType = "classifiers.knn";

template <class T>
const T* optional_input(const PortValues& in, const char* port) {
  return in.has(port) ? &in.get<T>(port) : nullptr;
}

std::string layout_text(const std::vector<int>& layout) {
  std::string s;
  for (int b : layout) s += (s.empty() ? "" : "×") + std::to_string(b);
  return s.empty() ? "(none)" : s;
}

// The training examples of one object.
struct ObjectExamples {
  std::vector<Eigen::VectorXf> rows;
  std::vector<ExampleFacts> facts;
  std::vector<std::string> samples;
};

class KnnNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Nearest-neighbour classifier, one per feature (thesis §6.2–6.3). Fit: Algorithm 3 gives every training "
        "view a feature-space threshold — its largest distance to a physical neighbour (same object and viewing "
        "angle, camera-to-object distance within physical_threshold, eq. 6.2) — and a neighbourhood spanning all "
        "angles of the object (eq. 6.3); Algorithm 4 greedily keeps the views that cover the most others (§6.3.2). "
        "Run: bounded search (§6.3.3) — every label with a model whose threshold admits the histogram scores 1 "
        "(ties allowed), the rest 0; all zeros = unknown (scoring: margin grades the admitted labels instead). "
        "With start_from, the training views are added to an "
        "existing model store, each new object selected on its own examples (§7.6.2).");
    c.input<Histograms>("histograms", "one histogram per segment, of one feature");
    c.input<ViewTruth>("truth",
                       "ground truth of training views (classifiers.ground_truth over the same segments): "
                       "label, viewing angle, the object's segment; cached, so a refit renders no frame")
        .optional();
    c.input<Frame>("frame",
                   "instead of `truth` (not both): the frame, whose ground truth is read the same way; "
                   "with neither, the sample metadata is used")
        .optional();
    c.input<Segments>("segments", "the segments: their centroids give the camera-to-object distance").optional();
    c.output<ScoresList>("scores",
                         "per segment: > 0 for every label with an admitting model (1, or its margin), else 0");
    c.output<ScoresList>("nearest",
                         "scoring ratio or nearest_labels only, from the same scan: per segment the "
                         "`nearest_labels` labels nearest by their nearest model, scored (k - rank) / k");
    c.param_component("metric", "metric", "squared_chord",
                      "histogram distance; squared chord and Jeffreys did best in the thesis (§6.4)");
    c.param_float("min_coverage", 0.0,
                  "training frames with an instance image: skip the view unless the object's segment holds this share "
                  "of the object's measured pixels (split or range-cut objects make outlier physical neighbours); "
                  "0 = every view (the thesis)")
        .range(0.0, 1.0);
    c.param_float("physical_threshold", 0.10,
                  "views of the same object and angle this close in camera-to-object "
                  "distance are physical neighbours (§6.3.2)")
        .min(0.0)
        .unit("m");
    c.param_int("viewing_angles", 6,
                "the training set's viewing angles, equally spaced (§3.4: 0°, 60°, …, 300°); "
                "each view's angle is rounded to the nearest")
        .range(1, 360);
    c.param_enum(
        "search", "auto", {"auto", "kdtree", "scan"},
        "auto: kdtree for histograms of up to 64 bins, scan above (where the tree stops pruning, BENCHMARKS.md); "
        "kdtree: FLANN kd-tree candidates where FLANN supports the metric (l2, l1, chi2, squared_chord, "
        "jeffreys), else the scan; scan: exact comparison with every model. Same answers (§6.3.3)");
    c.param_string("models_dir", "", "if set, the model store directory is written here once the models are known");
    c.param_string("start_from", "", "a model store directory to start from: training views are added to it (§7.6.2)");
    c.param_string("label", "", "if set, every training view is labelled this (learning a new object)");
    c.param_string(
        "feature_source", "",
        "how the histograms were made, as JSON {\"type\": ..., \"params\": {...}}: recorded in the model store's "
        "manifest, and a store made from other feature parameters is refused (`homesight learn` fills it in from "
        "the node feeding `histograms`); empty = not recorded, not checked");
    c.param_string("store_digest", "",
                   "identity of start_from's contents (ignored by the node; `homesight learn` sets "
                   "it, so the state cache never reuses a state made from an older store)");
    c.param_int("threads", 2, "threads for model selection (the result is the same for any number)").range(1, 256);
    c.param_enum(
        "scoring", "admitted", {"admitted", "margin", "ratio", "nearest_labels"},
        "admitted (§6.3.3): 1 for every label with a model admitting the histogram (several = a tie); "
        "margin: those labels graded by 1 - d/threshold; ratio: the nearest model's label only, graded "
        "by the distance ratio to the nearest model of another label; nearest_labels: the `nearest_labels` labels "
        "whose "
        "nearest models are nearest, graded 1, (k-1)/k, ... (for fusion.veto) (docs/classifiers.md, \"Scoring\")");
    c.param_float("nearest_gap", 0.0,
                  "nearest output and scoring: nearest_labels — if > 0, the labels score only "
                  "when the n ≤ nearest_labels nearest are set apart: the next label's nearest model is 1/nearest_gap "
                  "times farther than the nearest label's; else none (unknown)")
        .range(0.0, 1.0);
    c.param_int("nearest_labels", 3, "scoring: nearest_labels — how many labels, by their nearest model, score")
        .range(1, 100000);
    c.param_float("ratio", 0.8,
                  "scoring: ratio — the nearest label's score is 1 - (d1/d2)/ratio, unknown when "
                  "d1/d2 ≥ ratio (d1, d2: the nearest models of the best and the next label)")
        .range(1e-3, 1.0);
    c.param_enum("selection", "greedy", {"greedy", "all"},
                 "greedy: Algorithm 4 keeps the views that cover the most others (§6.3.2); all: every training view "
                 "is a model (with its eq. 6.2 threshold), for scoring: ratio, which needs dense models");
    c.param_float("exclusive", 0.0,
                  "0 = eq. 6.2 as the thesis (§6.3.2); f > 0: each model's threshold is capped at f times its distance "
                  "to the nearest training view of another object, so no model admits another object's view (one "
                  "cropped physical neighbour otherwise widens a threshold until every query ties)")
        .range(0.0, 1.0);
    c.trainable();
  }

  void configure(const Params& p) override {
    name_ = p.node();
    metric_name_ = p.string("metric");
    metric_ = p.component<DistanceMetric>("metric");
    physical_threshold_ = p.number("physical_threshold");
    viewing_angles_ = static_cast<int>(p.integer("viewing_angles"));
    const std::string search = p.string("search");
    mode_ = search == "scan" ? SearchMode::Scan : search == "kdtree" ? SearchMode::KdTree : SearchMode::Auto;
    models_dir_ = p.string("models_dir");
    start_from_ = p.string("start_from");
    label_ = p.string("label");
    min_coverage_ = p.number("min_coverage");
    const std::string source = p.string("feature_source");
    feature_source_ = Json();
    if (!source.empty()) {
      try {
        feature_source_ = Json::parse(source);
      } catch (const Json::exception& e) {
        throw config_error("feature_source is not JSON (" + std::string(e.what()) + ")")
            .node(name_)
            .param("feature_source");
      }
    }
    threads_ = static_cast<int>(p.integer("threads"));
    const std::string scoring = p.string("scoring");
    scoring_ = scoring == "margin"           ? Scoring::Margin
               : scoring == "ratio"          ? Scoring::Ratio
               : scoring == "nearest_labels" ? Scoring::NearestLabels
                                             : Scoring::Admitted;
    ratio_ = p.number("ratio");
    nearest_k_ = static_cast<int>(p.integer("nearest_labels"));
    nearest_gap_ = p.number("nearest_gap");
    exclusive_ = p.number("exclusive");
    keep_all_ = p.string("selection") == "all";
  }

  // Each training sample leaves only its object's histogram and physical facts behind, so
  // thousands of training frames fit in memory.

  void fit_start() override {
    fit_store_ = ModelStore();
    if (!start_from_.empty()) {
      fit_store_ = ModelStore::read_directory(start_from_);
      check_store(fit_store_, start_from_);
    } else {
      fit_store_.metric = metric_name_;
      fit_store_.feature_source = feature_source_;
      fit_store_.physical_threshold = physical_threshold_;
      fit_store_.viewing_angles = viewing_angles_;
    }
    fit_views_.clear();
    fit_seen_ = 0;
    skipped_ = 0;
  }

  // Groups the training views by object.
  bool fit_sample(const TrainingSample& s) override {
    ++fit_seen_;
    ModelStore& store = fit_store_;
    const auto& hists = s.inputs.get<Histograms>("histograms");
    const Segments* segments = optional_input<Segments>(s.inputs, "segments");
    std::optional<ViewTruth> made;
    const ViewTruth* truth = sample_truth(optional_input<ViewTruth>(s.inputs, "truth"),
                                          optional_input<Frame>(s.inputs, "frame"), segments, made, name_);
    const auto views = training_views(s.info, truth, segments, hists.size(), label_, name_, min_coverage_);
    if (views.empty()) {
      ++skipped_;
      return true;
    }
    for (const TrainingView& view : views) {
      const Histogram& h = hists[view.segment];
      if (store.layout.empty() && store.objects.empty()) {
        store.feature = h.feature;
        store.layout = h.layout.empty() ? std::vector<int>{static_cast<int>(h.bins.size())} : h.layout;
      }
      check_histogram(h, store, s.info.id);
      auto& o = fit_views_[view.label];
      o.rows.push_back(h.bins);
      o.facts.push_back({angle_index(view.viewing_angle, store.viewing_angles), view.distance, view.variant});
      o.samples.push_back(view.variant == 0 ? s.info.id : s.info.id + "/part " + std::to_string(view.segment));
    }
    return true;
  }

  void fit_finish() override {
    const auto t0 = std::chrono::steady_clock::now();
    ModelStore store = std::move(fit_store_);
    fit_store_ = ModelStore();
    std::map<std::string, ObjectExamples> by_object = std::move(fit_views_);
    fit_views_.clear();
    const std::size_t seen = fit_seen_;
    if (by_object.empty() && store.objects.empty())
      throw data_error("no usable training view among " + std::to_string(seen) +
                       " samples (each needs a label and a segment showing its object)")
          .node(name_);
    metric_->set_layout(store.layout);

    // Algorithms 3 and 4, object by object (independent, so in parallel).
    std::vector<std::pair<std::string, ObjectExamples*>> work;
    for (auto& [label, ex] : by_object) work.emplace_back(label, &ex);
    std::vector<StoredObject> learnt(work.size());
    parallel_for(work.size(), threads_, [&](std::size_t k) {
      const ObjectExamples& ex = *work[k].second;
      RowMatrix h(static_cast<Eigen::Index>(ex.rows.size()), store.bins());
      for (std::size_t i = 0; i < ex.rows.size(); ++i) h.row(static_cast<Eigen::Index>(i)) = ex.rows[i].transpose();
      const ObjectSelection sel = keep_all_ ? keep_all_models(h, ex.facts, *metric_, store.physical_threshold)
                                            : select_models(h, ex.facts, *metric_, store.physical_threshold);
      StoredObject& o = learnt[k];
      o.label = work[k].first;
      o.examples = ex.rows.size();
      o.histograms.resize(static_cast<Eigen::Index>(sel.models.size()), h.cols());
      for (std::size_t m = 0; m < sel.models.size(); ++m) {
        const auto i = static_cast<std::size_t>(sel.models[m]);
        o.histograms.row(static_cast<Eigen::Index>(m)) = h.row(static_cast<Eigen::Index>(i));
        o.models.push_back({ex.samples[i], sel.thresholds[m], ex.facts[i].angle, ex.facts[i].distance, sel.covered[m]});
      }
    });
    if (exclusive_ > 0.0) cap_thresholds(learnt, work, store);
    // New objects are appended; new views of a known object add to its models (§7.6.2).
    for (auto& o : learnt) {
      auto it = std::find_if(store.objects.begin(), store.objects.end(),
                             [&](const StoredObject& x) { return x.label == o.label; });
      if (it == store.objects.end()) {
        store.objects.push_back(std::move(o));
        continue;
      }
      RowMatrix joined(it->histograms.rows() + o.histograms.rows(), it->histograms.cols());
      joined << it->histograms, o.histograms;
      it->histograms = std::move(joined);
      it->models.insert(it->models.end(), o.models.begin(), o.models.end());
      it->examples += o.examples;
    }
    selection_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    learnt_objects_ = learnt.size();
    use(std::move(store));
  }

  // Caps each new model's threshold by its distance to every other object's views: this fit's
  // training views and the store's models of other labels.
  void cap_thresholds(std::vector<StoredObject>& learnt,
                      const std::vector<std::pair<std::string, ObjectExamples*>>& work, const ModelStore& store) const {
    parallel_for(learnt.size(), threads_, [&](std::size_t k) {
      StoredObject& o = learnt[k];
      Eigen::Index rows = 0;
      for (std::size_t j = 0; j < work.size(); ++j)
        if (j != k) rows += static_cast<Eigen::Index>(work[j].second->rows.size());
      for (const auto& so : store.objects)
        if (so.label != o.label) rows += so.histograms.rows();
      RowMatrix others(rows, store.bins());
      Eigen::Index r = 0;
      for (std::size_t j = 0; j < work.size(); ++j)
        if (j != k)
          for (const auto& h : work[j].second->rows) others.row(r++) = h.transpose();
      for (const auto& so : store.objects)
        if (so.label != o.label) others.middleRows(r, so.histograms.rows()) = so.histograms, r += so.histograms.rows();
      std::vector<float> t;
      for (const auto& m : o.models) t.push_back(m.threshold);
      t = exclusive_thresholds(o.histograms, t, others, *metric_, exclusive_);
      for (std::size_t m = 0; m < o.models.size(); ++m) o.models[m].threshold = t[m];
    });
  }

  void save_state(std::ostream& os) const override {
    if (!trained_) throw internal_error("classifiers.knn has no models to save").node(name_);
    store_.write_state(os);
  }

  void load_state(std::istream& is) override {
    ModelStore s = ModelStore::read_state(is, "classifiers.knn state");
    check_store(s, "classifiers.knn state");
    metric_->set_layout(s.layout);
    selection_ms_ = -1;
    use(std::move(s));
  }

  void process(ProcessContext& ctx) override {
    if (!trained_)
      throw config_error("classifiers.knn has no models: fit it on a training source (or load its state)")
          .node(ctx.node());
    const auto& hists = ctx.in<Histograms>("histograms");
    const std::vector<std::string> labels = store_.labels();
    const bool scans = scoring_ == Scoring::Ratio || scoring_ == Scoring::NearestLabels;
    ScoresList out, nearest_out;
    out.reserve(hists.size());
    for (const auto& h : hists) {
      check_histogram(h, store_, ctx.sample().id);
      Scores s;
      s.labels = labels;
      s.values = Eigen::VectorXf::Zero(static_cast<Eigen::Index>(labels.size()));
      if (scans) {
        // One scan of every model gives both answers.
        const Eigen::VectorXf nearest = nearest_per_label(h.bins, s.values.size());
        Scores ranked = s;
        nearest_labels_score(nearest, ranked.values);
        ranked.confidence = ranked.values.size() ? ranked.values.maxCoeff() : 0.0f;
        if (scoring_ == Scoring::Ratio)
          ratio_score(nearest, s.values);
        else
          s.values = ranked.values;
        nearest_out.push_back(std::move(ranked));
      } else {
        for (int m : search_.admitted(h.bins)) {
          float& v = s.values[model_object_[static_cast<std::size_t>(m)]];
          v = std::max(v, scoring_ == Scoring::Margin ? margin(h.bins, m) : 1.0f);
        }
      }
      const auto found = (s.values.array() > 0.0f).count();  // labels admitted
      s.confidence = found > 0 ? s.values.maxCoeff() : 0.0f;
      count(ctx, "queries");
      if (found == 0) count(ctx, "unknown");
      if (found > 1) count(ctx, "ties");
      out.push_back(std::move(s));
    }
    ctx.out("scores", std::move(out));
    if (scans) ctx.out("nearest", std::move(nearest_out));
  }

  // How deep inside model m's threshold the query lies: 1 on the model, → 0 at the threshold (a
  // model with threshold 0 admits only exact matches, at margin 1). Never 0: it was admitted.
  float margin(const Eigen::VectorXf& query, int m) const {
    const float t = search_.threshold(m);
    if (!(t > 0.0f)) return 1.0f;
    return std::max(1e-6f, 1.0f - search_.distance_to(query, m) / t);
  }

  // The distance-ratio test (Lowe 2004, §7.1) over labels, on `nearest` = nearest_per_label():
  // the nearest model's label is the answer when the nearest model of any other label is clearly
  // farther, d1/d2 < ratio; its score 1 - (d1/d2)/ratio. A view between two objects, or unlike
  // all (background), stays unknown.
  void ratio_score(const Eigen::VectorXf& nearest, Eigen::VectorXf& values) const {
    if (nearest.size() < 2) return;
    Eigen::Index best = 0;
    nearest.minCoeff(&best);
    float second = std::numeric_limits<float>::infinity();
    for (Eigen::Index l = 0; l < nearest.size(); ++l)
      if (l != best) second = std::min(second, nearest[l]);
    if (!(second > 0.0f) || !std::isfinite(second)) return;
    const float r = nearest[best] / second;
    if (r < float(ratio_)) values[best] = std::max(1e-6f, 1.0f - r / float(ratio_));
  }

  // The labels ranked by their nearest model; the first k score (k - rank) / k. With a gap
  // ratio they score only when some count n ≤ k of nearest labels is clearly nearer than the
  // next, d1 / d(n+1) < gap — Lowe's ratio test over a group of labels: the view is one of a few
  // objects (one shape in several colours), so another feature may choose among the k. A view
  // with no such gap — unlike every object, as background is — gets no labels.
  void nearest_labels_score(const Eigen::VectorXf& nearest, Eigen::VectorXf& values) const {
    std::vector<Eigen::Index> order(static_cast<std::size_t>(nearest.size()));
    for (Eigen::Index l = 0; l < nearest.size(); ++l) order[static_cast<std::size_t>(l)] = l;
    std::stable_sort(order.begin(), order.end(),
                     [&](Eigen::Index a, Eigen::Index b) { return nearest[a] < nearest[b]; });
    int k = std::min<int>(nearest_k_, static_cast<int>(order.size()));
    if (nearest_gap_ > 0.0 && k > 0) {
      const float d1 = nearest[order[0]];
      bool gap = false;
      for (int n = 1; n <= k && !gap && std::size_t(n) < order.size(); ++n) {
        const float next = nearest[order[std::size_t(n)]];
        gap = std::isfinite(next) && next > 0.0f && d1 / next < float(nearest_gap_);
      }
      if (!gap) k = 0;
    }
    for (int r = 0; r < k; ++r) {
      const Eigen::Index l = order[static_cast<std::size_t>(r)];
      if (std::isfinite(nearest[l])) values[l] = float(k - r) / float(k);
    }
  }

  // Per label, the distance to its nearest model (+inf for a label without models).
  Eigen::VectorXf nearest_per_label(const Eigen::VectorXf& query, Eigen::Index labels) const {
    Eigen::VectorXf d;
    search_.distances(query, d);
    Eigen::VectorXf nearest = Eigen::VectorXf::Constant(labels, std::numeric_limits<float>::infinity());
    for (Eigen::Index m = 0; m < d.size(); ++m) {
      float& n = nearest[model_object_[static_cast<std::size_t>(m)]];
      n = std::min(n, d[m]);
    }
    return nearest;
  }

  void reset() override {
    queries_ = 0;
    unknown_ = 0;
    ties_ = 0;
  }

  // The run's counts come from each sample's share (ProcessContext::report), so a sample whose
  // scores came from the cache counts too.
  void add_to_report(const SampleInfo&, const Json& share) override {
    queries_ += share.value("queries", std::size_t(0));
    unknown_ += share.value("unknown", std::size_t(0));
    ties_ += share.value("ties", std::size_t(0));
  }

  // Not in the state: a model read from the cache reports it from its cache entry.
  Json fit_report() const override { return {{"skipped_training_samples", skipped_}}; }

  Json report() override {
    if (!trained_) return nullptr;
    Json objects = Json::array();
    std::size_t examples = 0, zero = 0;
    for (const auto& o : store_.objects) {
      Json thresholds = Json::array();
      for (const auto& m : o.models) {
        thresholds.push_back(m.threshold);
        zero += !(m.threshold > 0.0f);
      }
      objects.push_back(
          {{"label", o.label}, {"examples", o.examples}, {"models", o.models.size()}, {"thresholds", thresholds}});
      examples += o.examples;
    }
    Json r = {{"feature", store_.feature},
              {"layout", store_.layout},
              {"metric", store_.metric},
              {"search", search_.uses_kdtree() ? "kdtree" : "scan"},
              {"physical_threshold", store_.physical_threshold},
              {"examples", examples},
              {"models", store_.model_count()},
              {"search_radius", search_.radius()},
              {"zero_threshold_models", zero},
              {"objects", objects}};
    // A model without physical neighbours has threshold 0 (eq. 6.2 over an empty set, as the
    // thesis' figure 6-2 toy treats views A and B) and admits only its own histogram. When every
    // model is such, the node answers unknown for every view: say why.
    if (store_.model_count() && zero == store_.model_count())
      r["warning"] =
          "every model has threshold 0: no training view has a physical neighbour (same object and angle, "
          "camera distance within physical_threshold " +
          std::to_string(store_.physical_threshold) +
          " m), so every query is unknown; the training set needs denser distances (docs/classifiers.md)";
    if (selection_ms_ >= 0) r["timing"] = {{"selection_ms", selection_ms_}};
    if (!models_dir_.empty()) r["models_dir"] = models_dir_;
    const std::size_t q = queries_;
    if (q) r["run"] = {{"queries", q}, {"unknown", unknown_.load()}, {"ties", ties_.load()}};
    return r;
  }

 private:
  static void count(ProcessContext& ctx, const char* key) {
    Json& n = ctx.report()[key];
    n = n.is_number_unsigned() ? n.get<std::size_t>() + 1 : std::size_t(1);
  }

  // A store made with another metric or threshold would give other neighbourhoods: refuse it.
  void check_store(const ModelStore& s, const std::string& what) const {
    if (s.metric != metric_name_)
      throw config_error(what + ": the models were selected with metric '" + s.metric + "', this node uses '" +
                         metric_name_ + "'")
          .node(name_)
          .param("metric");
    if (std::abs(s.physical_threshold - physical_threshold_) > 1e-12)
      throw config_error(what + ": the models were selected with physical_threshold " +
                         std::to_string(s.physical_threshold) + ", this node uses " +
                         std::to_string(physical_threshold_))
          .node(name_)
          .param("physical_threshold");
    if (!s.feature_source.is_null() && !feature_source_.is_null() && s.feature_source != feature_source_)
      throw config_error(what + ": the models were made from the histograms of " + s.feature_source.dump() +
                         ", this node's come from " + feature_source_.dump())
          .node(name_)
          .param("feature_source");
  }

  void check_histogram(const Histogram& h, const ModelStore& s, const std::string& sample) const {
    if (s.layout.empty()) return;
    const bool same = h.layout.empty() ? h.bins.size() == s.bins() : h.layout == s.layout;
    if (!same || h.bins.size() != s.bins() || (!h.feature.empty() && !s.feature.empty() && h.feature != s.feature))
      throw data_error("histogram '" + h.feature + "' " + layout_text(h.layout) + " (" + std::to_string(h.bins.size()) +
                       " bins) does not match the models: '" + s.feature + "' " + layout_text(s.layout))
          .node(name_)
          .port("histograms")
          .sample(sample);
  }

  void use(ModelStore s) {
    store_ = std::move(s);
    RowMatrix all(static_cast<Eigen::Index>(store_.model_count()), store_.bins());
    std::vector<float> thresholds;
    model_object_.clear();
    Eigen::Index row = 0;
    for (std::size_t k = 0; k < store_.objects.size(); ++k) {
      const auto& o = store_.objects[k];
      if (o.histograms.rows()) all.middleRows(row, o.histograms.rows()) = o.histograms;
      row += o.histograms.rows();
      for (const auto& m : o.models) {
        thresholds.push_back(m.threshold);
        model_object_.push_back(static_cast<Eigen::Index>(k));
      }
    }
    search_ = BoundedSearch(std::move(all), std::move(thresholds), metric_, metric_name_, mode_);
    trained_ = true;
    if (!models_dir_.empty()) store_.write_directory(models_dir_);
  }

  std::string name_ = kType;
  std::string metric_name_;
  std::shared_ptr<DistanceMetric> metric_;
  double physical_threshold_ = 0.10;
  int viewing_angles_ = 6;
  SearchMode mode_ = SearchMode::Auto;
  std::string models_dir_, start_from_, label_;
  double min_coverage_ = 0.0;  // training views whose segment holds less of the object are skipped
  Json feature_source_;
  int threads_ = 2;
  enum class Scoring { Admitted, Margin, Ratio, NearestLabels } scoring_ = Scoring::Admitted;
  double ratio_ = 0.8;        // scoring: ratio
  int nearest_k_ = 3;         // scoring: nearest_labels
  double nearest_gap_ = 0.0;  // nearest labels end at the first d1/d(k+1) < gap; 0: always nearest_k_
  double exclusive_ = 0.0;
  bool keep_all_ = false;  // selection: all

  ModelStore store_;
  BoundedSearch search_;
  std::vector<Eigen::Index> model_object_;  // model row → object (label) index
  bool trained_ = false;
  std::size_t skipped_ = 0, learnt_objects_ = 0;
  double selection_ms_ = -1;
  // Between fit_start() and fit_finish(): the store being extended and the views gathered so far.
  ModelStore fit_store_;
  std::map<std::string, ObjectExamples> fit_views_;
  std::size_t fit_seen_ = 0;
  std::atomic<std::size_t> queries_{0}, unknown_{0}, ties_{0};
};

}  // namespace

void register_knn(Registry& r) { r.node<KnnNode>(kType); }

}  // namespace homesight::classifiers
