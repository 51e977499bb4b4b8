// The cached ground truth (classifiers.ground_truth → ViewTruth) gives the classifiers exactly the
// training views the frame gives: on simulated offline frames, segmented, with the parts
// segmentation.partial_views adds while training, for several min_coverage, after the round trip
// through the cache's binary form. The reference is the rule as it read the frame directly.
#include <sstream>

#include "classifier_fixtures.h"
#include "classifier_internals.h"
#include "homesight/types/geometry.h"

using namespace homesight;
using namespace homesight::classifiers;

namespace {

// The rule as it was written against the frame (rules 1 and 2 of training_view.h, coverage,
// label, angle, distance), kept here as the reference the truth must reproduce.
std::optional<std::size_t> reference_segment(const Frame& f, const Segments& segs) {
  if (segs.empty()) return std::nullopt;
  if (f.object_id >= 0 && !f.instance_labels.empty()) {
    const auto wanted = static_cast<std::uint16_t>(f.object_id + 1);
    std::size_t best = 0, best_hits = 0;
    for (std::size_t k = 0; k < segs.size(); ++k) {
      if (segs[k].part_of >= 0) continue;
      std::size_t hits = 0;
      for (int i : segs[k].indices)
        if (i >= 0 && std::size_t(i) < f.instance_labels.size() && f.instance_labels[std::size_t(i)] == wanted) ++hits;
      if (hits > best_hits) best = k, best_hits = hits;
    }
    if (best_hits == 0) return std::nullopt;
    return best;
  }
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < segs.size(); ++k)
    if (segs[k].part_of < 0 && (!best || segs[k].point_count() > segs[*best].point_count())) best = k;
  return best;
}

double reference_coverage(const Frame& f, const Segment& s) {
  if (f.object_id < 0 || f.instance_labels.empty() || !f.cloud) return 1.0;
  const auto wanted = static_cast<std::uint16_t>(f.object_id + 1);
  const std::size_t n = std::min(f.cloud->points.size(), f.instance_labels.size());
  std::size_t measured = 0, held = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (f.instance_labels[i] == wanted && std::isfinite(f.cloud->points[i].z)) ++measured;
  for (int i : s.indices)
    if (i >= 0 && std::size_t(i) < n && f.instance_labels[std::size_t(i)] == wanted) ++held;
  return measured ? double(held) / double(measured) : 1.0;
}

struct Simulated {
  SampleInfo info;
  Frame frame;
  Segments segments;  // with the training parts
};

std::vector<Simulated> simulated_training_set() {
  const Registry& r = test::plugin_registry();
  NodeHarness source(r, "io.simulator", "preset: offline\nseed: 3\nobjects: 3\nper_angle: 3");
  std::vector<SampleInfo> infos = dynamic_cast<SourceNode&>(source.node()).enumerate();
  REQUIRE(infos.size() == 3 * 6 * 3);
  std::vector<Frame> frames;
  for (const auto& info : infos) frames.push_back(source.sample(info).process().get<Frame>("frame"));

  NodeHarness floor(r, "segmentation.calibrate_floor", "mode: fit");
  std::vector<TrainingSample> calib;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    TrainingSample t = floor.training_sample(infos[k]);
    t.inputs.set("frame", Value::make(frames[k]));
    calib.push_back(std::move(t));
  }
  floor.fit(calib);
  // demo.yaml's wide limits: near views that fill the image, far ones, cut ones.
  NodeHarness segment(r, "segmentation.geometric", "max_distance: 4.5\nborder_margin: 0.0\nmax_voxels: 100000");
  NodeHarness parts(r, "segmentation.partial_views");
  parts.fitting(true);
  std::vector<Simulated> out;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Value frame = Value::make(frames[k]);
    floor.input("frame", frame);
    const Value plane = floor.process().get("plane");
    segment.input("frame", frame).input("plane", plane);
    const Value segs = segment.process().get("segments");
    parts.input("frame", frame).input("segments", segs);
    out.push_back({infos[k], frames[k], parts.process().get<Segments>("segments")});
  }
  return out;
}

// The truth as classifiers.ground_truth makes it, written and read back as the cache does.
ViewTruth cached_truth(const Simulated& s) {
  const Registry& r = test::plugin_registry();
  NodeHarness node(r, "classifiers.ground_truth");
  node.input("frame", Value::make(s.frame)).input("segments", Value::make(s.segments));
  const Value truth = node.process().get("truth");
  const TypeOps* ops = r.find_type("ViewTruth");
  REQUIRE(ops);
  REQUIRE(ops->write);
  std::stringstream bytes;
  ops->write(truth, bytes);
  return ops->read(bytes).get<ViewTruth>();
}

void check_same(const std::vector<TrainingView>& a, const std::vector<TrainingView>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].segment == b[i].segment);
    CHECK(a[i].label == b[i].label);
    CHECK(a[i].viewing_angle == b[i].viewing_angle);  // bit for bit, not approximately
    CHECK(a[i].distance == b[i].distance);
    CHECK(a[i].variant == b[i].variant);
  }
}

}  // namespace

TEST_CASE("training views from the cached truth equal those from the frame, parts and min_coverage included") {
  const std::vector<Simulated> set = simulated_training_set();
  std::size_t with_parts = 0, dropped_by_coverage = 0, views = 0, missed = 0;
  for (const Simulated& s : set) {
    const ViewTruth truth = cached_truth(s);
    REQUIRE(truth.segments.size() == s.segments.size());
    CHECK(truth.object_label == s.frame.object_label);
    CHECK(truth.has_instances);
    const auto ref = reference_segment(s.frame, s.segments);
    CHECK(object_segment(&truth, &s.segments, s.segments.size()) == ref);
    CHECK(object_segment(&s.frame, &s.segments, s.segments.size()) == ref);
    missed += !ref;
    for (std::size_t k = 0; k < s.segments.size(); ++k) {
      CHECK(truth.segments[k].coverage == reference_coverage(s.frame, s.segments[k]));
      CHECK(object_coverage(s.frame, s.segments[k]) == truth.segments[k].coverage);
    }
    for (double min_coverage : {0.0, 0.5, 0.9}) {
      const auto from_frame = training_views(s.info, &s.frame, &s.segments, s.segments.size(), "", "n", min_coverage);
      const auto from_truth = training_views(s.info, &truth, &s.segments, s.segments.size(), "", "n", min_coverage);
      check_same(from_frame, from_truth);
      // The reference: the whole view, its label and distance, dropped below min_coverage.
      const bool kept = ref && !(min_coverage > 0.0 && reference_coverage(s.frame, s.segments[*ref]) < min_coverage);
      REQUIRE(from_truth.empty() == !kept);
      if (!kept) {
        dropped_by_coverage += ref && min_coverage > 0.0;
        continue;
      }
      CHECK(from_truth[0].segment == *ref);
      CHECK(from_truth[0].label == s.frame.object_label);
      CHECK(from_truth[0].viewing_angle == s.frame.viewing_angle);
      CHECK(from_truth[0].distance == double(s.segments[*ref].centroid.norm()));
      std::size_t parts = 0;
      for (const Segment& seg : s.segments) parts += seg.part_of == int(*ref);
      CHECK(from_truth.size() == 1 + parts);
      with_parts += parts > 0;
      views += from_truth.size();
    }
  }
  // The set exercises every branch: parts, views min_coverage drops, and views it keeps.
  CHECK(with_parts > 0);
  CHECK(dropped_by_coverage > 0);
  CHECK(views > set.size());
  MESSAGE(set.size() << " samples, " << views << " views, " << missed << " missed, " << dropped_by_coverage
                     << " dropped by min_coverage");
}

TEST_CASE("a truth made for other segments, or both truth and frame connected, is refused naming the port") {
  SampleInfo info;
  info.id = "s";
  Frame f = test::labelled_frame("cup");
  Segments segs(2);
  segs[0].indices = {0, 1};
  segs[1].indices = {2};
  ViewTruth t = view_truth(f, &segs);
  t.segments.pop_back();
  CHECK_THROWS_WITH_AS(training_view(info, &t, &segs, 2, "", "knn"),
                       doctest::Contains("the ground truth describes 1 segments, `segments` has 2"), Error);
  std::optional<ViewTruth> made;
  CHECK_THROWS_WITH_AS(sample_truth(&t, &f, &segs, made, "knn"), doctest::Contains("both `truth` and `frame`"), Error);
  CHECK(sample_truth(nullptr, &f, &segs, made, "knn") == &*made);
  CHECK(made->segments.size() == 2);
  CHECK(sample_truth(nullptr, nullptr, &segs, made, "knn") == nullptr);
}
