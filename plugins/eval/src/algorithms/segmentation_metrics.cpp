#include "segmentation_metrics.h"

#include <cmath>
#include <string>

#include "homesight/error.h"

namespace homesight::eval {

FrameCounts count_frame(const Frame& frame, const LabelImage& labels, double max_distance) {
  FrameCounts out;
  if (!frame.cloud) throw data_error("the frame has no point cloud");
  const std::size_t n = frame.cloud->points.size();
  if (frame.class_labels.size() != n)
    throw data_error(
        "the frame has no per-pixel ground truth (class labels: " + std::to_string(frame.class_labels.size()) +
        " for " + std::to_string(n) + " points); eval.segmentation needs a source that knows it (the simulator)");
  if (labels.labels.size() != n)
    throw data_error("the label image has " + std::to_string(labels.labels.size()) + " pixels, the frame " +
                     std::to_string(n));
  const float zmax = float(max_distance);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t pred = labels.labels[i];
    const auto& p = frame.cloud->points[i];
    if (pred == kSegInvalid || !std::isfinite(p.z)) continue;
    const std::uint8_t truth = frame.class_labels[i];
    auto tally = [&](MeasureCounts& m, bool rejected_is_object) {
      ++m.pixels;
      for (int c = 0; c < 3; ++c) {
        const std::uint8_t code = std::uint8_t(c + 1);  // PixelClass and SegLabel agree on 1..3
        const bool is_truth = truth == code;
        const bool is_pred = pred == code || (c == 2 && rejected_is_object && pred == kSegRejected);
        m.cls[c].truth += is_truth;
        m.cls[c].predicted += is_pred;
        m.cls[c].hit += is_truth && is_pred;
      }
    };
    if (truth < out.confusion.size() && pred < out.confusion[0].size()) ++out.confusion[truth][pred];
    tally(out.strict, false);
    if (p.z <= zmax) tally(out.in_range, true);
  }
  return out;
}

namespace {
const char* const kNames[3] = {"floor", "wall", "object"};
Json ratio(std::uint64_t a, std::uint64_t b) { return b ? Json(double(a) / double(b)) : Json(nullptr); }
}  // namespace

Json precision_json(const MeasureCounts& m) {
  Json j = Json::object();
  for (int c = 0; c < 3; ++c) j[kNames[c]] = ratio(m.cls[c].hit, m.cls[c].predicted);
  return j;
}

Json confusion_json(const FrameCounts& c) {
  static const char* const truth_names[5] = {"none", "floor", "wall", "object", "other"};
  static const char* const code_names[6] = {"invalid", "floor", "wall", "object", "rejected", "too_far"};
  Json j = Json::object();
  for (std::size_t t = 0; t < c.confusion.size(); ++t) {
    Json row = Json::object();
    for (std::size_t k = 0; k < c.confusion[t].size(); ++k) row[code_names[k]] = c.confusion[t][k];
    j[truth_names[t]] = std::move(row);
  }
  return j;
}

Json recall_json(const MeasureCounts& m) {
  Json j = Json::object();
  for (int c = 0; c < 3; ++c) j[kNames[c]] = ratio(m.cls[c].hit, m.cls[c].truth);
  return j;
}

}  // namespace homesight::eval
