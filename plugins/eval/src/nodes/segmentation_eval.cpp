// eval.segmentation — thesis §4.4 / Table 4.2: pixel-wise precision and recall of floor, wall and
// object over a dataset, and the segmentation nodes' time per frame. Registers eval.scene_picture
// too (segmentation_picture.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "homesight/atomic_file.h"
#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/types/timing.h"
#include "homesight/registry.h"
#include "algorithms/segmentation_metrics.h"
#include "algorithms/segmentation_picture.h"

namespace homesight::eval {
namespace {

Json mean_p95(std::vector<double> ms) {
  if (ms.empty()) return Json{{"mean", nullptr}, {"p95", nullptr}};
  double sum = 0;
  for (double m : ms) sum += m;
  // Nearest-rank 95th percentile, as the executor's profile.
  const std::size_t rank = std::size_t(std::ceil(0.95 * double(ms.size())));
  const std::size_t k = rank ? rank - 1 : 0;
  std::nth_element(ms.begin(), ms.begin() + std::ptrdiff_t(k), ms.end());
  return Json{{"mean", sum / double(ms.size())}, {"p95", ms[k]}};
}

class SegmentationEval : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Pixel-wise micro precision and recall of floor, wall and object over the dataset (thesis §4.4, Table 4.2's "
        "layout), from a segmentation node's label image against the frame's ground truth, plus the milliseconds "
        "per frame of the segmentation nodes whose timing is wired in. Two measures: strict (every measured pixel; "
        "only kept candidates count as object) and in_range (pixels beyond max_distance left out; kept and "
        "rejected candidates count as object). results.json: precision.{floor,wall,object}, "
        "recall.{floor,wall,object}, the same under in_range, ms_per_frame.{mean,p95} (the wired nodes together) "
        "and ms_per_frame.nodes.<node>.{mean,p95}, confusion.<true class>.<painted code> (measured pixels). Artifact: "
        "segmentation.csv (Table 4.2).");
    c.input<Frame>("frame", "the frame with ground truth (class_labels)");
    c.input<LabelImage>(
        "labels", "the segmentation's label image (codes 0 invalid, 1 floor, 2 wall, 3 object, 4 rejected, 5 too far)");
    c.input<Timing>("timing", "the timing outputs of the segmentation node(s) that made the labels")
        .optional()
        .multiple();
    c.param_float("max_distance", 3.0, "the distance filter's range, for the in_range measure (Table 4.1, §4.3.2)")
        .unit("m")
        .min(0.0);
    c.param_string("method", "", "a name for the table (default: the first timed node's name)");
  }
  void configure(const Params& p) override {
    max_distance_ = p.number("max_distance");
    method_ = p.string("method");
  }
  void process(ProcessContext& ctx) override {
    FrameCounts counts;
    try {
      counts = count_frame(ctx.in<Frame>("frame"), ctx.in<LabelImage>("labels"), max_distance_);
    } catch (Error& e) {
      throw e.node(ctx.node()).sample(ctx.sample().id);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    total_.add(counts);
    ++frames_;
    double sum = 0;
    for (const Value& v : ctx.inputs("timing")) {
      const Timing& t = v.get<Timing>();
      by_node_[t.node].push_back(t.ms);
      sum += t.ms;
    }
    // The wiring fixes the order of the timing inputs, so the first one names the method.
    if (first_node_.empty() && !ctx.inputs("timing").empty())
      first_node_ = ctx.inputs("timing").front().get<Timing>().node;
    if (!ctx.inputs("timing").empty()) per_frame_.push_back(sum);
  }
  void reset() override {
    std::lock_guard<std::mutex> lock(mutex_);
    total_ = {};
    frames_ = 0;
    by_node_.clear();
    per_frame_.clear();
  }
  Json report() override {
    std::lock_guard<std::mutex> lock(mutex_);
    Json ms = mean_p95(per_frame_);
    Json nodes = Json::object();
    for (const auto& [n, v] : by_node_) nodes[n] = mean_p95(v);
    ms["nodes"] = std::move(nodes);
    return Json{
        {"method", name()},
        {"frames", frames_},
        {"precision", precision_json(total_.strict)},
        {"recall", recall_json(total_.strict)},
        {"in_range", {{"precision", precision_json(total_.in_range)}, {"recall", recall_json(total_.in_range)}}},
        {"ms_per_frame", std::move(ms)},
        {"confusion", confusion_json(total_)},
        {"pixels", {{"strict", total_.strict.pixels}, {"in_range", total_.in_range.pixels}}}};
  }
  void write_artifacts(const std::string& dir) override {
    const Json r = report();
    auto cell = [](const Json& v) {
      if (v.is_null()) return std::string("");
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.4f", v.get<double>());
      return std::string(buf);
    };
    std::string csv = "method,class,precision,recall,in_range_precision,in_range_recall\n";
    for (const char* c : {"floor", "wall", "object"})
      csv += name() + "," + c + "," + cell(r["precision"][c]) + "," + cell(r["recall"][c]) + "," +
             cell(r["in_range"]["precision"][c]) + "," + cell(r["in_range"]["recall"][c]) + "\n";
    write_file_atomic(dir + "/segmentation.csv", csv);
  }

 private:
  std::string name() const { return !method_.empty() ? method_ : (first_node_.empty() ? "segmentation" : first_node_); }

  double max_distance_ = 3.0;
  std::string method_, first_node_;
  std::mutex mutex_;
  FrameCounts total_;
  std::size_t frames_ = 0;
  std::map<std::string, std::vector<double>> by_node_;
  std::vector<double> per_frame_;
};

}  // namespace

void register_segmentation_eval(Registry& r) { r.node<SegmentationEval>("eval.segmentation"); }

}  // namespace homesight::eval
