// eval.recognition as a node: ground truth from the instance image and the sample metadata,
// answers from ScoresList, the map measures from a multiview node's map and detections.
#include "homesight/harness.h"
#include "homesight/types/detection.h"
#include "homesight/types/frame.h"
#include "homesight/types/scores.h"
#include "homesight/types/segment.h"
#include "homesight/types/semantic_map.h"
#include "test_support.h"

using namespace homesight;

namespace {

// A 1x8 frame: pixels 0-2 show object 0 (instance 1), 3-5 object 1 (instance 2), 6-7 background.
Frame frame() {
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  for (int i = 0; i < 8; ++i) {
    pcl::PointXYZRGBA p;
    p.x = float(i), p.y = 0, p.z = 1;
    c->push_back(p);
  }
  c->width = 8, c->height = 1;
  Frame f;
  f.cloud = c;
  f.instance_labels = {1, 1, 1, 2, 2, 2, 0, 0};
  return f;
}

Segments segments(std::vector<std::vector<int>> parts) {
  Segments out;
  for (auto& p : parts) {
    Segment s;
    s.indices = std::move(p);
    out.push_back(std::move(s));
  }
  return out;
}

Scores scores(std::vector<float> v) {
  Scores s;
  s.labels = {"cup", "mug", "bowl"};
  s.values = Eigen::Map<Eigen::VectorXf>(v.data(), Eigen::Index(v.size()));
  s.confidence = s.values.maxCoeff();
  return s;
}

SampleInfo sample(std::size_t index, std::string sequence = "") {
  SampleInfo s;
  s.id = "f" + std::to_string(index);
  s.index = index;
  s.sequence = std::move(sequence);
  s.meta = Json{{"objects", {{{"id", 0}, {"name", "cup"}}, {{"id", 1}, {"name", "mug"}}}}};
  return s;
}

}  // namespace

TEST_CASE("candidates are matched to objects by their pixels' majority instance and scored") {
  NodeHarness h(test::plugin_registry(), "eval.recognition");
  // Frame 0: a cup candidate (2 of 3 pixels cup) answered cup; a mug candidate answered cup and
  // mug (a tie); a background candidate answered bowl.
  h.sample(sample(0));
  h.input("frame", Value::make(frame()))
      .input("segments", Value::make(segments({{0, 1, 6}, {3, 4, 5}, {6, 7, 2}})))
      .input("scores", Value::make(ScoresList{scores({0.9f, 0.1f, 0}), scores({0.5f, 0.5f, 0}), scores({0, 0, 1})}));
  h.process();
  // Frame 1: the mug answered mug (0/1 vector); the cup unknown (all zeros).
  h.sample(sample(1));
  h.input("frame", Value::make(frame()))
      .input("segments", Value::make(segments({{3, 4}, {0, 1, 2}})))
      .input("scores", Value::make(ScoresList{scores({0, 1, 0}), scores({0, 0, 0})}));
  h.process();
  const Json r = h.node().report();
  CHECK(r["candidates"] == 5);
  CHECK(r["views"] == 4);
  CHECK(r["background"] == 1);
  CHECK(r["recall"].get<double>() == doctest::Approx(3.0 / 4));         // cup, tie(mug), mug
  CHECK(r["strict_recall"].get<double>() == doctest::Approx(2.0 / 4));  // cup, mug
  CHECK(r["ties"].get<double>() == doctest::Approx(1.0 / 4));
  CHECK(r["unknown"].get<double>() == doctest::Approx(1.0 / 4));
  CHECK(r["avg_labels"].get<double>() == doctest::Approx(4.0 / 4));  // 1 + 2 + 1 + 0
  CHECK(r["label_set"] == Json::array({"bowl", "cup", "mug"}));
  CHECK(r["per_object"]["cup"] == Json{{"views", 2}, {"right", 1}, {"recall", 0.5}});
  CHECK(r["per_object"]["mug"] == Json{{"views", 2}, {"right", 2}, {"recall", 1.0}});
  CHECK(r["object_recall"] == 1.0);
  // Background answers are left out by default: bowl has no false positive.
  CHECK(r["per_label"]["bowl"]["fp"] == 0);
  CHECK(r["per_label"]["cup"]["fp"] == 1);  // the mug's tie
  CHECK(r["confusion"]["rows"] == Json::array({"cup", "mug"}));
  CHECK(r["confusion"]["columns"] == Json::array({"bowl", "cup", "mug", "tie", "unknown"}));
  CHECK(r["confusion"]["counts"] == Json::array({Json::array({0, 1, 0, 0, 1}), Json::array({0, 0, 1, 1, 0})}));
  // PR over the highest score: cup .9 right, mug 1 right, the tie .5 right → one curve of precision 1.
  CHECK(r["pr_area"].get<double>() == doctest::Approx(3.0 / 4));
  CHECK_FALSE(r.contains("correct_objects"));

  NodeHarness b(test::plugin_registry(), "eval.recognition", "count_background: true");
  b.sample(sample(0));
  b.input("frame", Value::make(frame()))
      .input("segments", Value::make(segments({{6, 7}})))
      .input("scores", Value::make(ScoresList{scores({0, 0, 1})}));
  b.process();
  const Json rb = b.node().report();
  CHECK(rb["per_label"]["bowl"]["fp"] == 1);
  CHECK(rb["confusion"]["rows"] == Json::array({"background"}));
  CHECK(rb["recall"].is_null());  // no object view at all
}

TEST_CASE("bad input: score count, missing ground truth, a map without detections") {
  NodeHarness h(test::plugin_registry(), "eval.recognition");
  h.sample(sample(0));
  h.input("frame", Value::make(frame()))
      .input("segments", Value::make(segments({{0}, {1}})))
      .input("scores", Value::make(ScoresList{scores({1, 0, 0})}));
  CHECK_THROWS_WITH(h.process(), doctest::Contains("got 1 score vectors for 2 segments"));
  Frame no_truth = frame();
  no_truth.instance_labels.clear();
  h.input("frame", Value::make(no_truth))
      .input("segments", Value::make(segments({{0}})))
      .input("scores", Value::make(ScoresList{scores({1, 0, 0})}));
  CHECK_THROWS_WITH(h.process(), doctest::Contains("no instance image"));
  h.input("frame", Value::make(frame()))
      .input("segments", Value::make(segments({{0}})))
      .input("scores", Value::make(ScoresList{scores({1, 0, 0})}))
      .input("map", Value::make(SemanticMap{}));
  CHECK_THROWS_WITH(h.process(), doctest::Contains("needs 'detections'"));
}

TEST_CASE("multi-view: map objects get the majority truth of their candidates; the last map counts") {
  NodeHarness h(test::plugin_registry(), "eval.recognition");
  auto map_object = [](int id, std::string label, double x) {
    MapObject o;
    o.id = id;
    o.label = std::move(label);
    o.position = Eigen::Vector3d(x, 0, 0);
    return o;
  };
  auto detection = [](int segment, double x) {
    Detection d;
    d.segment = segment;
    d.position = Eigen::Vector3d(x, 0, 0);
    return d;
  };
  // Frame 0: the cup joins object 0, the mug object 1.
  SemanticMap m0;
  m0.sequence = "run";
  m0.objects = {map_object(0, "cup", 1.0), map_object(1, "undecided", 2.0)};
  h.sample(sample(0, "run"));
  h.input("frame", Value::make(frame()))
      .input("segments", Value::make(segments({{0, 1, 2}, {3, 4, 5}})))
      .input("scores", Value::make(ScoresList{scores({1, 0, 0}), scores({1, 1, 0})}))
      .input("map", Value::make(m0))
      .input("detections", Value::make(Detections{detection(0, 1.0), detection(1, 2.0)}));
  h.process();
  // Frame 1: the mug again (object 1, now decided mug, moved), and background becomes object 2.
  SemanticMap m1;
  m1.sequence = "run";
  m1.objects = {map_object(0, "cup", 1.0), map_object(1, "mug", 2.1), map_object(2, "bowl", 3.0)};
  h.sample(sample(1, "run"));
  h.input("frame", Value::make(frame()))
      .input("segments", Value::make(segments({{3, 4}, {6, 7}})))
      .input("scores", Value::make(ScoresList{scores({0, 1, 0}), scores({0, 0, 1})}))
      .input("map", Value::make(m1))
      .input("detections", Value::make(Detections{detection(0, 2.1), detection(1, 3.0)}));
  h.process();
  const Json r = h.node().report();
  CHECK(r["map_objects"] == 3);
  CHECK(r["correct_objects"] == 2);  // cup and mug; object 2 is background
  CHECK(r["map_precision"].get<double>() == doctest::Approx(2.0 / 3));
  CHECK(r["true_objects"] == 2);
  CHECK(r["map_recall"] == 1.0);
  REQUIRE(r["map"].size() == 3);
  CHECK(r["map"][1] == Json{{"sequence", "run"}, {"id", 1}, {"label", "mug"}, {"truth", "mug"}, {"correct", true}});
  CHECK(r["map"][2]["truth"] == "background");
}
