// classifiers.mlp: the feed-forward network classifier (thesis §5.4, §5.6).
#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include "homesight/registry.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"
#include "algorithms/mlp_model.h"
#include "algorithms/mlp_training.h"
#include "algorithms/training_view.h"

namespace homesight::classifiers {
namespace {

constexpr const char* kType = "classifiers.mlp";

template <class T>
const T* optional_input(const PortValues& in, const char* port) {
  return in.has(port) ? &in.get<T>(port) : nullptr;
}
template <class T>
const T* optional_input(const ProcessContext& ctx, const char* port) {
  return ctx.has(port) ? &ctx.in<T>(port) : nullptr;
}

// The histograms of every connected feature, checked to cover the same segments.
std::vector<const Histograms*> feature_lists(const std::vector<Value>& values, const std::string& sample) {
  std::vector<const Histograms*> lists;
  for (const auto& v : values) lists.push_back(&v.get<Histograms>());
  for (const auto* l : lists)
    if (l->size() != lists.front()->size())
      throw data_error("the connected features give " + std::to_string(lists.front()->size()) + " and " +
                       std::to_string(l->size()) + " histograms: they must describe the same segments")
          .node(kType)
          .port("histograms")
          .sample(sample);
  return lists;
}

std::vector<InputBlock> blocks_of(const std::vector<const Histograms*>& lists, std::size_t segment) {
  std::vector<InputBlock> b;
  for (const auto* l : lists) b.push_back({(*l)[segment].feature, static_cast<int>((*l)[segment].bins.size())});
  return b;
}

std::string blocks_text(const std::vector<InputBlock>& blocks) {
  MlpModel m;
  m.blocks = blocks;
  return m.layout_text();
}

// One segment's histograms, concatenated in port order.
void concatenate(const std::vector<const Histograms*>& lists, std::size_t segment, Eigen::Ref<Eigen::VectorXf> out) {
  Eigen::Index at = 0;
  for (const auto* l : lists) {
    const auto& bins = (*l)[segment].bins;
    out.segment(at, bins.size()) = bins;
    at += bins.size();
  }
}

class MlpNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Feed-forward neural network (thesis §5.4): the connected histograms of a segment, concatenated in the "
        "order given, feed `hidden` sigmoid units and a softmax output per training label (with bias units). "
        "Trained (§5.4.1) with iRprop− on a seeded random 90/10 split, one epoch at a time, stopping when the "
        "validation MSE rose `patience` epochs in a row and keeping the best weights. `folds` × `inits` networks "
        "(the §5.6 protocol is 2 × 2) are trained and their outputs averaged; report() gives each network's "
        "measures and their mean. Training views: docs/classifiers.md (the segment that shows the object).");
    c.input<Histograms>("histograms", "one histogram per segment for each connected feature").multiple();
    c.input<ViewTruth>("truth",
                       "ground truth (classifiers.ground_truth over the same segments): label and the "
                       "object's segment; cached, so a refit renders no frame")
        .optional();
    c.input<Frame>("frame", "instead of `truth` (not both): the frame, whose ground truth is read the same way")
        .optional();
    c.input<Segments>("segments", "the segments the histograms describe (to find the object's segment)").optional();
    c.output<ScoresList>("scores", "softmax over the training labels per segment; confidence = the winning activation");
    c.param_int("hidden", 50, "hidden sigmoid units (thesis §5.4)").range(1, 100000);
    c.param_int("max_epochs", 1000, "upper bound on training epochs (§5.4.1 stops on the validation error first)")
        .min(1);
    c.param_int("patience", 5, "stop when the validation MSE rose this many epochs in a row (§5.4.1)").min(1);
    c.param_float("validation_fraction", 0.1, "share of each label's training samples that validates (§5.4.1: 10%)")
        .range(0.0, 0.5);
    c.param_int("folds", 1, "random 90/10 splits to train on (§5.6 protocol: 2)").range(1, 16);
    c.param_int("inits", 1, "random initialisations per split (§5.6 protocol: 2)").range(1, 16);
    c.param_int("seed", 1, "seed of the splits and initial weights");
    c.param_float("eta_plus", 1.2, "Rprop step growth η+ (§5.4.1, Igel & Hüsken 2000)").range(1.0, 10.0);
    c.param_float("eta_minus", 0.5, "Rprop step shrink η−").range(0.0, 1.0);
    c.param_float("delta0", 0.1, "Rprop initial step Δ0").min(0.0);
    c.param_float("delta_min", 1e-6, "Rprop smallest step Δmin").min(0.0);
    c.param_float("delta_max", 50.0, "Rprop largest step Δmax").min(0.0);
    c.param_string("label", "", "if set, every training view is labelled this (instead of its ground truth)");
    c.param_string("export", "",
                   "if set, the gathered training rows (raw concatenated inputs and labels) are also written to "
                   "this file, and the labelled run views' rows appended to <file>.test, to measure training "
                   "alone on them (bench/mlp)");
    c.param_int("threads", 2, "threads for training (the result is the same for any number)").range(1, 256);
    c.trainable();
  }

  void configure(const Params& p) override {
    name_ = p.node();
    settings_.hidden = static_cast<int>(p.integer("hidden"));
    settings_.max_epochs = static_cast<int>(p.integer("max_epochs"));
    settings_.patience = static_cast<int>(p.integer("patience"));
    settings_.validation_fraction = p.number("validation_fraction");
    settings_.threads = static_cast<int>(p.integer("threads"));
    settings_.rprop.eta_plus = static_cast<float>(p.number("eta_plus"));
    settings_.rprop.eta_minus = static_cast<float>(p.number("eta_minus"));
    settings_.rprop.delta0 = static_cast<float>(p.number("delta0"));
    settings_.rprop.delta_min = static_cast<float>(p.number("delta_min"));
    settings_.rprop.delta_max = static_cast<float>(p.number("delta_max"));
    if (settings_.rprop.delta_min > settings_.rprop.delta_max)
      throw config_error("delta_min must not exceed delta_max").node(name_).param("delta_min");
    folds_ = static_cast<int>(p.integer("folds"));
    inits_ = static_cast<int>(p.integer("inits"));
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
    label_ = p.string("label");
    export_ = p.string("export");
  }

  // A training sample leaves only its view's concatenated histograms behind, so thousands of
  // training frames fit in memory.

  void fit_start() override {
    fit_labels_.clear();
    fit_rows_.clear();
    fit_blocks_.clear();
    fit_seen_ = 0;
    skipped_ = 0;
  }

  // One view per sample, and one per part of it (segmentation.partial_views).
  bool fit_sample(const TrainingSample& s) override {
    ++fit_seen_;
    const auto lists = feature_lists(s.inputs.all("histograms"), s.info.id);
    if (lists.empty()) throw config_error("no histograms connected").node(name_).port("histograms");
    const Segments* segments = optional_input<Segments>(s.inputs, "segments");
    std::optional<ViewTruth> made;
    const ViewTruth* truth = sample_truth(optional_input<ViewTruth>(s.inputs, "truth"),
                                          optional_input<Frame>(s.inputs, "frame"), segments, made, name_);
    const auto views = training_views(s.info, truth, segments, lists.front()->size(), label_, name_);
    if (views.empty()) {
      ++skipped_;
      return true;
    }
    for (const TrainingView& view : views) {
      const auto b = blocks_of(lists, view.segment);
      if (fit_blocks_.empty())
        fit_blocks_ = b;
      else if (!same_layout(b, fit_blocks_))
        throw data_error("this sample's histograms are " + blocks_text(b) + ", earlier samples' " +
                         blocks_text(fit_blocks_))
            .node(name_)
            .sample(s.info.id);
      int total = 0;
      for (const auto& x : b) total += x.bins;
      Eigen::VectorXf x(total);
      concatenate(lists, view.segment, x);
      fit_rows_.push_back(std::move(x));
      fit_labels_.push_back(view.label);
    }
    return true;
  }

  void fit_finish() override {
    std::vector<std::string> view_labels = std::move(fit_labels_);
    std::vector<Eigen::VectorXf> rows = std::move(fit_rows_);
    const std::vector<InputBlock> blocks = std::move(fit_blocks_);
    fit_labels_.clear();
    fit_rows_.clear();
    fit_blocks_.clear();
    const std::size_t seen = fit_seen_;
    std::set<std::string> distinct(view_labels.begin(), view_labels.end());
    if (distinct.size() < 2)
      throw data_error("the training set gives " + std::to_string(distinct.size()) + " label(s) (" +
                       std::to_string(rows.size()) + " usable views of " + std::to_string(seen) +
                       " samples): a classifier needs at least 2")
          .node(name_);

    MlpTrainingSet set;
    set.labels.assign(distinct.begin(), distinct.end());
    set.blocks = blocks;
    std::map<std::string, int> index;
    for (std::size_t i = 0; i < set.labels.size(); ++i) index[set.labels[i]] = static_cast<int>(i);
    set.x.resize(static_cast<Eigen::Index>(rows.size()), rows.front().size());
    set.y.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      set.x.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
      set.y[i] = index[view_labels[i]];
    }
    rows.clear();
    if (!export_.empty()) {
      std::ofstream os(export_, std::ios::binary);
      if (os) set.write(os);
      if (!os) throw data_error("cannot write the training set to " + export_).node(name_).param("export");
      std::ofstream(export_ + ".test", std::ios::binary | std::ios::trunc);  // this fit's run views follow
    }
    MlpModel m = train_mlp_model(std::move(set), folds_, inits_, seed_, settings_);
    m.networks.front().summary["skipped_samples"] = skipped_;
    model_ = std::move(m);
    trained_ = true;
    reset();
  }

  void save_state(std::ostream& os) const override {
    if (!trained_) throw internal_error("classifiers.mlp has no trained network to save").node(name_);
    model_.write(os);
  }

  void load_state(std::istream& is) override {
    MlpModel m = MlpModel::read(is, settings_.hidden, "classifiers.mlp state");
    if (static_cast<int>(m.networks.size()) != folds_ * inits_)
      throw data_error("classifiers.mlp state: " + std::to_string(m.networks.size()) +
                       " networks, this node is configured for " + std::to_string(folds_) + " folds × " +
                       std::to_string(inits_) + " inits")
          .node(name_);
    model_ = std::move(m);
    trained_ = true;
    reset();
  }

  void process(ProcessContext& ctx) override {
    if (!trained_)
      throw config_error("classifiers.mlp has no trained network: fit it on a training source (or load its state)")
          .node(ctx.node());
    const auto lists = feature_lists(ctx.inputs("histograms"), ctx.sample().id);
    if (lists.empty()) throw config_error("no histograms connected").node(ctx.node()).port("histograms");
    const std::size_t segments = lists.front()->size();
    ScoresList out;
    out.reserve(segments);
    const Segments* segs = ctx.has("segments") ? &ctx.in<Segments>("segments") : nullptr;
    std::optional<ViewTruth> made;
    const ViewTruth* truth = sample_truth(optional_input<ViewTruth>(ctx, "truth"), optional_input<Frame>(ctx, "frame"),
                                          segs, made, ctx.node());
    // The labelled view of this sample (for the per-network run measures), or `segments` (none).
    std::size_t truth_segment = segments;
    check_truth_fits(truth, segs, ctx.node(), ctx.sample().id);
    if (truth && !truth->object_label.empty() && (!segs || segs->size() == segments))
      truth_segment = object_segment(truth, segs, segments).value_or(segments);
    Eigen::VectorXf x(model_.inputs());
    std::vector<Eigen::VectorXf> each;
    for (std::size_t k = 0; k < segments; ++k) {
      const auto b = blocks_of(lists, k);
      if (!same_layout(b, model_.blocks))
        throw data_error("histograms are " + blocks_text(b) + ", the network was trained on " + model_.layout_text())
            .node(ctx.node())
            .port("histograms")
            .sample(ctx.sample().id);
      concatenate(lists, k, x);
      model_.standardise(x);
      Scores s;
      s.labels = model_.labels;
      s.values = model_.predict(x, truth_segment == k ? &each : nullptr);
      s.confidence = s.values.size() ? s.values.maxCoeff() : 0.0f;
      if (truth_segment == k) {
        count_run_answer(ctx, truth->object_label, each);
        if (!export_.empty()) export_test_row(truth->object_label, lists, k);
      }
      out.push_back(std::move(s));
    }
    ctx.out("scores", std::move(out));
  }

  void reset() override {
    std::lock_guard<std::mutex> lock(mutex_);
    run_seen_ = 0;
    run_right_.assign(model_.networks.size(), 0);
    run_ensemble_right_ = 0;
  }

  Json report() override {
    if (!trained_) return nullptr;
    Json nets = Json::array();
    Json train_ms = Json::array();  // wall times: results.json moves them to `timing`
    double val_acc = 0, val_mse = 0;
    for (const auto& n : model_.networks) {
      nets.push_back(n.summary);
      if (n.train_ms >= 0) train_ms.push_back(n.train_ms);
      val_acc += n.summary.value("validation_accuracy", 0.0);
      val_mse += n.summary.value("validation_mse", 0.0);
    }
    const double count = static_cast<double>(model_.networks.size());
    Json r = {{"labels", model_.labels},
              {"inputs", model_.layout_text()},
              {"hidden", settings_.hidden},
              {"networks", nets},
              {"mean_validation_accuracy", val_acc / count},
              {"mean_validation_mse", val_mse / count}};
    if (!train_ms.empty()) r["timing"] = {{"train_ms", train_ms}};
    std::lock_guard<std::mutex> lock(mutex_);
    if (run_seen_ > 0) {
      // §5.6: the measure of each network on the labelled run views, and their mean.
      Json acc = Json::array();
      double sum = 0;
      for (std::size_t right : run_right_) {
        const double a = static_cast<double>(right) / static_cast<double>(run_seen_);
        acc.push_back(a);
        sum += a;
      }
      r["run"] = {{"labelled_views", run_seen_},
                  {"accuracy_per_network", acc},
                  {"mean_accuracy", sum / count},
                  {"ensemble_accuracy", static_cast<double>(run_ensemble_right_) / static_cast<double>(run_seen_)}};
    }
    return r;
  }

 private:
  static bool same_layout(const std::vector<InputBlock>& a, const std::vector<InputBlock>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].bins != b[i].bins || a[i].feature != b[i].feature) return false;
    return true;
  }

  // A labelled run view: does each network (and the average) name its label?
  // Into the sample's report share (add_to_report counts it, also when the scores were cached).
  void count_run_answer(ProcessContext& ctx, const std::string& label, const std::vector<Eigen::VectorXf>& each) const {
    const auto it = std::find(model_.labels.begin(), model_.labels.end(), label);
    if (it == model_.labels.end()) return;  // an object the network never learnt
    const Eigen::Index want = it - model_.labels.begin();
    Eigen::VectorXf mean = Eigen::VectorXf::Zero(static_cast<Eigen::Index>(model_.labels.size()));
    Json& share = ctx.report();
    if (share.is_null())
      share = {{"seen", 0}, {"right", std::vector<std::size_t>(each.size(), 0)}, {"ensemble_right", 0}};
    share["seen"] = share["seen"].get<std::size_t>() + 1;
    for (std::size_t n = 0; n < each.size(); ++n) {
      Eigen::Index best;
      each[n].maxCoeff(&best);
      share["right"][n] = share["right"][n].get<std::size_t>() + (best == want);
      mean += each[n];
    }
    Eigen::Index best;
    mean.maxCoeff(&best);
    share["ensemble_right"] = share["ensemble_right"].get<std::size_t>() + (best == want);
  }

  void add_to_report(const SampleInfo&, const Json& share) override {
    std::lock_guard<std::mutex> lock(mutex_);
    run_seen_ += share.value("seen", std::size_t(0));
    const Json& right = share.value("right", Json::array());
    for (std::size_t n = 0; n < right.size() && n < run_right_.size(); ++n)
      run_right_[n] += right[n].get<std::size_t>();
    run_ensemble_right_ += share.value("ensemble_right", std::size_t(0));
  }

  // With `export`: a labelled run view's raw row, appended to `<export>.test` as its label index
  // (int32, -1 for a label never learnt) and the row's floats, for bench/mlp's test recall.
  void export_test_row(const std::string& label, const std::vector<const Histograms*>& lists, std::size_t segment) {
    const auto it = std::find(model_.labels.begin(), model_.labels.end(), label);
    const std::int32_t index = it == model_.labels.end() ? -1 : static_cast<std::int32_t>(it - model_.labels.begin());
    Eigen::VectorXf x(model_.inputs());
    concatenate(lists, segment, x);
    std::lock_guard<std::mutex> lock(mutex_);
    std::ofstream os(export_ + ".test", std::ios::binary | std::ios::app);
    os.write(reinterpret_cast<const char*>(&index), sizeof index);
    os.write(reinterpret_cast<const char*>(x.data()), static_cast<std::streamsize>(x.size() * sizeof(float)));
    if (!os) throw data_error("cannot write the test rows to " + export_ + ".test").node(name_).param("export");
  }

  std::string name_ = kType;
  MlpTrainSettings settings_;
  int folds_ = 1, inits_ = 1;
  std::uint64_t seed_ = 1;
  std::string label_, export_;
  MlpModel model_;
  bool trained_ = false;
  std::size_t skipped_ = 0;
  // Between fit_start() and fit_finish(): the views gathered so far.
  std::vector<std::string> fit_labels_;
  std::vector<Eigen::VectorXf> fit_rows_;
  std::vector<InputBlock> fit_blocks_;
  std::size_t fit_seen_ = 0;

  std::mutex mutex_;
  std::size_t run_seen_ = 0, run_ensemble_right_ = 0;
  std::vector<std::size_t> run_right_;
};

}  // namespace

void register_mlp(Registry& r) { r.node<MlpNode>(kType); }

}  // namespace homesight::classifiers
