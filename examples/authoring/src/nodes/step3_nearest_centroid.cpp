// Step 3, a trainable node: ladder.nearest_centroid learns one mean histogram per object label
// while the training set streams past, saves it as its state, and answers each candidate with
// the label of the nearest mean under a chosen metric (a component, step 2).
#include <istream>
#include <limits>
#include <map>
#include <memory>
#include <ostream>

#include "homesight/components/metric.h"
#include "homesight/node.h"
#include "homesight/registry.h"
#include "homesight/serialize.h"
#include "homesight/types/frame.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"

namespace ladder {
namespace {

using namespace homesight;

constexpr char kStateTag[] = "ladder.nearest_centroid/1";

class NearestCentroid : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Nearest-centroid classifier: fit averages each object's training histograms; a candidate gets the "
        "label of the nearest average (score 1, the rest 0), or none when it is farther than max_distance");
    c.input<Histograms>("histograms", "one histogram per segment");
    c.input<Frame>("frame", "training views: the object_label of the object they show");
    c.output<ScoresList>("scores", "per segment: 1 for the nearest label, 0 for the others; confidence 1 - d1/d2");
    c.param_component("metric", "metric", "ladder_canberra", "distance between a histogram and a label's mean");
    c.param_float("max_distance", 0.0, "answer unknown beyond this distance (0 = always answer)").min(0.0);
    c.trainable();
  }
  void configure(const Params& p) override {
    metric_ = p.component<DistanceMetric>("metric");
    max_distance_ = static_cast<float>(p.number("max_distance"));
  }

  // --- fit: the executor calls fit_start, fit_sample per training sample (in order), fit_finish.
  void fit_start() override {
    sums_.clear();
    histograms_ = unlabelled_ = 0;
  }
  bool fit_sample(const TrainingSample& s) override {
    const std::string& label = s.inputs.get<Frame>("frame").object_label;
    if (label.empty()) {
      ++unlabelled_;
      return true;  // true: keep offering samples
    }
    for (const Histogram& h : s.inputs.get<Histograms>("histograms")) {
      auto& [sum, count] = sums_[label];
      if (sum.size() == 0) sum = Eigen::VectorXf::Zero(h.bins.size());
      if (sum.size() != h.bins.size()) throw data_error("histograms of different sizes").port("histograms");
      sum += h.bins;
      ++count;
      layout_ = h.layout;
      ++histograms_;
    }
    return true;
  }
  void fit_finish() override {
    labels_.clear();
    means_.resize(Eigen::Index(sums_.size()), sums_.empty() ? 0 : sums_.begin()->second.first.size());
    for (const auto& [label, entry] : sums_) {
      means_.row(Eigen::Index(labels_.size())) = entry.first.transpose() / float(entry.second);
      labels_.push_back(label);
    }
    sums_.clear();
    metric_->set_layout(layout_);
  }
  Json fit_report() const override { return {{"training_histograms", histograms_}, {"unlabelled_views", unlabelled_}}; }

  // --- state: what save_state writes, load_state reads back (the cache and `run --state` use it).
  void save_state(std::ostream& os) const override {
    bin::write_string(os, kStateTag);
    bin::write_vector(os, layout_);
    bin::write<std::uint64_t>(os, labels_.size());
    for (std::size_t k = 0; k < labels_.size(); ++k) {
      bin::write_string(os, labels_[k]);
      const Eigen::VectorXf row = means_.row(Eigen::Index(k)).transpose();
      bin::write_vector(os, std::vector<float>(row.data(), row.data() + row.size()));
    }
  }
  void load_state(std::istream& is) override {
    if (bin::read_string(is) != kStateTag) throw data_error("not a ladder.nearest_centroid state");
    layout_ = bin::read_vector<int>(is);
    const auto n = bin::read<std::uint64_t>(is);
    if (n > bin::kMaxElements) throw data_error("corrupt ladder.nearest_centroid state");
    labels_.clear();
    std::vector<std::vector<float>> rows;
    for (std::uint64_t k = 0; k < n; ++k) {
      labels_.push_back(bin::read_string(is));
      rows.push_back(bin::read_vector<float>(is));
      if (rows.back().size() != rows.front().size()) throw data_error("corrupt ladder.nearest_centroid state");
    }
    means_.resize(Eigen::Index(n), n ? Eigen::Index(rows.front().size()) : 0);
    for (std::size_t k = 0; k < rows.size(); ++k)
      means_.row(Eigen::Index(k)) = Eigen::Map<const Eigen::RowVectorXf>(rows[k].data(), means_.cols());
    metric_->set_layout(layout_);
  }

  // --- run: reentrant, reads only the fitted model.
  void process(ProcessContext& ctx) override {
    const Histograms& hists = ctx.in<Histograms>("histograms");
    ScoresList out;
    long unknown = 0;
    for (const Histogram& h : hists) {
      Scores s;
      s.labels = labels_;
      s.values = Eigen::VectorXf::Zero(Eigen::Index(labels_.size()));
      if (h.bins.size() != means_.cols() && !labels_.empty())
        throw data_error("histogram of " + std::to_string(h.bins.size()) + " bins, the model has " +
                         std::to_string(means_.cols()))
            .port("histograms");
      Eigen::VectorXf d(means_.rows());
      if (d.size() > 0) metric_->distances(h.bins, means_, d);
      Eigen::Index best = -1;
      float d1 = std::numeric_limits<float>::infinity(), d2 = d1;
      for (Eigen::Index k = 0; k < d.size(); ++k) {
        if (d[k] < d1)
          d2 = d1, d1 = d[k], best = k;
        else if (d[k] < d2)
          d2 = d[k];
      }
      if (best >= 0 && (max_distance_ <= 0 || d1 <= max_distance_)) {
        s.values[best] = 1.0f;
        s.confidence = d2 > 0 && d2 < std::numeric_limits<float>::infinity() ? 1.0f - d1 / d2 : 1.0f;
      } else {
        ++unknown;
      }
      out.push_back(std::move(s));
    }
    // This sample's share of the report: the executor keeps it with the sample (and replays it
    // for a sample whose outputs came from the cache), then hands it to add_to_report in order.
    ctx.report() = {{"candidates", hists.size()}, {"unknown", unknown}};
    ctx.out("scores", std::move(out));
  }
  void reset() override { candidates_ = unknown_ = 0; }
  void add_to_report(const SampleInfo&, const Json& share) override {
    candidates_ += share.value("candidates", 0L);
    unknown_ += share.value("unknown", 0L);
  }
  Json report() override { return {{"labels", labels_.size()}, {"candidates", candidates_}, {"unknown", unknown_}}; }

 private:
  std::shared_ptr<DistanceMetric> metric_;
  float max_distance_ = 0;
  // The model (the state).
  std::vector<std::string> labels_;
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> means_;
  std::vector<int> layout_;
  // While fitting: per label, the sum of its histograms and how many.
  std::map<std::string, std::pair<Eigen::VectorXf, long>> sums_;
  long histograms_ = 0, unlabelled_ = 0;
  // The run's report, from the shares.
  long candidates_ = 0, unknown_ = 0;
};

}  // namespace

void register_step3(Registry& r) { r.node<NearestCentroid>("ladder.nearest_centroid"); }

}  // namespace ladder
