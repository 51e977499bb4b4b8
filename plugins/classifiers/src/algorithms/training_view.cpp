// Which segment of a training sample shows its object, and that view's ground truth.
#include "training_view.h"

#include <algorithm>
#include <cmath>

namespace homesight::classifiers {

namespace {

constexpr double kTwoPi = 6.283185307179586;

double meta_number(const SampleInfo& s, const char* key) {
  if (s.meta.is_object() && s.meta.contains(key) && s.meta[key].is_number()) return s.meta[key].get<double>();
  return std::numeric_limits<double>::quiet_NaN();
}

// The object's pixels with a measured depth (object_coverage's denominator). The frame has a
// cloud, an instance image and an object id.
std::size_t measured_object_pixels(const Frame& frame) {
  const auto wanted = static_cast<std::uint16_t>(frame.object_id + 1);
  const auto& pts = frame.cloud->points;
  const std::size_t n = std::min(pts.size(), frame.instance_labels.size());
  std::size_t measured = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (frame.instance_labels[i] == wanted && std::isfinite(pts[i].z)) ++measured;
  return measured;
}

// The object's pixels in `segment`: within the instance image (`pixels`), and within both the
// image and the cloud (`held`, object_coverage's numerator), counted in one walk.
struct SegmentPixels {
  std::size_t pixels = 0, held = 0;
};
SegmentPixels object_pixels_in(const Frame& frame, const Segment& segment) {
  const auto wanted = static_cast<std::uint16_t>(frame.object_id + 1);
  const std::size_t labels = frame.instance_labels.size();
  const std::size_t n = frame.cloud ? std::min(frame.cloud->points.size(), labels) : 0;
  SegmentPixels c;
  for (int i : segment.indices)
    if (i >= 0 && std::size_t(i) < labels && frame.instance_labels[std::size_t(i)] == wanted) {
      ++c.pixels;
      c.held += std::size_t(i) < n;
    }
  return c;
}

double share(std::size_t held, std::size_t measured) { return measured ? double(held) / double(measured) : 1.0; }

}  // namespace

double object_coverage(const Frame& frame, const Segment& segment) {
  if (frame.object_id < 0 || frame.instance_labels.empty() || !frame.cloud) return 1.0;
  return share(object_pixels_in(frame, segment).held, measured_object_pixels(frame));
}

ViewTruth view_truth(const Frame& frame, const Segments* segments) {
  ViewTruth t;
  t.object_label = frame.object_label;
  t.object_id = frame.object_id;
  t.has_instances = frame.object_id >= 0 && !frame.instance_labels.empty();
  t.viewing_angle = frame.viewing_angle;
  t.distance = frame.distance;
  if (!segments) return t;
  const bool coverable = t.has_instances && frame.cloud;
  const std::size_t measured = coverable ? measured_object_pixels(frame) : 0;
  t.segments.reserve(segments->size());
  for (const Segment& s : *segments) {
    SegmentTruth st;
    if (t.has_instances) {
      const SegmentPixels c = object_pixels_in(frame, s);
      st.object_pixels = c.pixels;
      if (coverable) st.coverage = share(c.held, measured);
    }
    t.segments.push_back(st);
  }
  return t;
}

const ViewTruth* sample_truth(const ViewTruth* truth, const Frame* frame, const Segments* segments,
                              std::optional<ViewTruth>& made, const std::string& node) {
  if (truth && frame)
    throw config_error(
        "both `truth` and `frame` are connected: connect only `truth` (the frame would be rendered "
        "for nothing)")
        .node(node)
        .port("frame");
  if (truth) return truth;
  if (!frame) return nullptr;
  made = view_truth(*frame, segments);
  return &*made;
}

void check_truth_fits(const ViewTruth* truth, const Segments* segments, const std::string& node,
                      const std::string& sample) {
  if (truth && segments && truth->segments.size() != segments->size())
    throw data_error("the ground truth describes " + std::to_string(truth->segments.size()) +
                     " segments, `segments` has " + std::to_string(segments->size()) +
                     ": make the truth from the segments this node reads")
        .node(node)
        .port("truth")
        .sample(sample);
}

std::optional<std::size_t> object_segment(const ViewTruth* truth, const Segments* segments,
                                          std::size_t histogram_count) {
  if (histogram_count == 0) return std::nullopt;
  if (!segments) {
    if (histogram_count == 1) return std::size_t(0);
    return std::nullopt;
  }
  if (segments->empty()) return std::nullopt;
  // Rule 1: the instance image names the object's pixels (segment indices are pixel indices of
  // the organized cloud).
  if (truth && truth->has_instances) {
    std::size_t best = 0, best_hits = 0;
    for (std::size_t k = 0; k < segments->size() && k < truth->segments.size(); ++k) {
      if ((*segments)[k].part_of >= 0) continue;
      const std::size_t hits = truth->segments[k].object_pixels;
      if (hits > best_hits) best = k, best_hits = hits;
    }
    if (best_hits == 0) return std::nullopt;
    return best;
  }
  // Rule 2: the largest segment (the first of equals).
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < segments->size(); ++k)
    if ((*segments)[k].part_of < 0 && (!best || (*segments)[k].point_count() > (*segments)[*best].point_count()))
      best = k;
  return best;
}

std::optional<std::size_t> object_segment(const Frame* frame, const Segments* segments, std::size_t histogram_count) {
  if (!frame) return object_segment(static_cast<const ViewTruth*>(nullptr), segments, histogram_count);
  const ViewTruth t = view_truth(*frame, segments);
  return object_segment(&t, segments, histogram_count);
}

std::optional<TrainingView> training_view(const SampleInfo& sample, const ViewTruth* truth, const Segments* segments,
                                          std::size_t histogram_count, const std::string& label_override,
                                          const std::string& node, double min_coverage) {
  if (segments && segments->size() != histogram_count)
    throw data_error(std::to_string(histogram_count) + " histograms for " + std::to_string(segments->size()) +
                     " segments: the histograms must come from these segments")
        .node(node)
        .sample(sample.id);
  if (!segments && histogram_count > 1)
    throw data_error("training sample has " + std::to_string(histogram_count) +
                     " segments and no `segments` input to tell which one shows the object: connect the "
                     "segments port")
        .node(node)
        .sample(sample.id);
  check_truth_fits(truth, segments, node, sample.id);
  const auto seg = object_segment(truth, segments, histogram_count);
  if (!seg) return std::nullopt;
  if (min_coverage > 0.0 && truth && segments && truth->segments[*seg].coverage < min_coverage) return std::nullopt;

  TrainingView v;
  v.segment = *seg;
  if (!label_override.empty())
    v.label = label_override;
  else if (truth && !truth->object_label.empty())
    v.label = truth->object_label;
  else if (sample.meta.is_object() && sample.meta.contains("object_label") && sample.meta["object_label"].is_string())
    v.label = sample.meta["object_label"].get<std::string>();
  if (v.label.empty()) return std::nullopt;

  v.viewing_angle = truth ? truth->viewing_angle : meta_number(sample, "viewing_angle");
  if (segments)
    v.distance = static_cast<double>((*segments)[v.segment].centroid.norm());
  else
    v.distance = truth ? truth->distance : meta_number(sample, "distance");
  return v;
}

std::optional<TrainingView> training_view(const SampleInfo& sample, const Frame* frame, const Segments* segments,
                                          std::size_t histogram_count, const std::string& label_override,
                                          const std::string& node, double min_coverage) {
  std::optional<ViewTruth> t;
  if (frame) t = view_truth(*frame, segments);
  return training_view(sample, t ? &*t : nullptr, segments, histogram_count, label_override, node, min_coverage);
}

namespace {

// Which border cut the part and how much of the whole it kept, as one small integer: parts
// cut alike from neighbouring views are alike, parts cut otherwise are not neighbours.
int cut_code(const Segment& whole, const Segment& part) {
  const BoundingBox &w = whole.bbox, &p = part.bbox;
  if (w.empty() || p.empty()) return 1;
  const double width = double(w.x1 - w.x0 + 1), height = double(w.y1 - w.y0 + 1);
  const double kept_x = double(p.x1 - p.x0 + 1) / width, kept_y = double(p.y1 - p.y0 + 1) / height;
  int side = 0;
  double kept = 1.0;
  if (kept_x <= kept_y)
    side = p.x0 > w.x0 ? 1 : 2, kept = kept_x;  // left border cut / right
  else
    side = p.y0 > w.y0 ? 3 : 4, kept = kept_y;  // top / bottom
  return side * 100 + int(std::lround(kept * 20.0));
}

}  // namespace

std::vector<TrainingView> training_views(const SampleInfo& sample, const ViewTruth* truth, const Segments* segments,
                                         std::size_t histogram_count, const std::string& label_override,
                                         const std::string& node, double min_coverage) {
  std::vector<TrainingView> views;
  const auto whole = training_view(sample, truth, segments, histogram_count, label_override, node, min_coverage);
  if (!whole) return views;
  views.push_back(*whole);
  if (!segments) return views;
  const Segment& object = (*segments)[whole->segment];
  for (std::size_t k = 0; k < segments->size(); ++k) {
    const Segment& s = (*segments)[k];
    if (s.part_of != int(whole->segment)) continue;
    TrainingView v = *whole;
    v.segment = k;
    v.distance = static_cast<double>(s.centroid.norm());
    v.variant = cut_code(object, s);
    views.push_back(v);
  }
  return views;
}

std::vector<TrainingView> training_views(const SampleInfo& sample, const Frame* frame, const Segments* segments,
                                         std::size_t histogram_count, const std::string& label_override,
                                         const std::string& node, double min_coverage) {
  std::optional<ViewTruth> t;
  if (frame) t = view_truth(*frame, segments);
  return training_views(sample, t ? &*t : nullptr, segments, histogram_count, label_override, node, min_coverage);
}

int angle_index(double angle, int count) {
  if (!std::isfinite(angle) || count < 1) return -1;
  const double step = kTwoPi / count;
  long long k = std::llround(angle / step) % count;
  if (k < 0) k += count;
  return static_cast<int>(k);
}

}  // namespace homesight::classifiers
