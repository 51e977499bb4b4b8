// classifiers.knn as a node: figure 6-3's toy search, unknowns, persistence, incremental learning.
#include <filesystem>

#include "classifier_fixtures.h"

using namespace homesight;
using namespace homesight::test;

namespace {

// Three views per object at one angle, 4 cm apart (all physical neighbours of each other),
// scattered ±`spread` around `centre`.
void add_object(NodeHarness& h, const std::string& label, float cx, float cy, float spread, const std::string& feature,
                std::vector<TrainingSample>& out) {
  const float dx[3] = {-spread, 0.0f, spread};
  for (int i = 0; i < 3; ++i)
    out.push_back(training_sample(h, label + "_" + std::to_string(i), vec({cx + dx[i], cy - dx[i]}), label, 0.0,
                                  1.0 + 0.04 * i, feature));
}

}  // namespace

TEST_CASE("figure 6-3: a red chair and a red sofa are one in colour, two in shape") {
  // Colour: both objects are red, their views overlap. Shape: they are far apart.
  NodeHarness colour(plugin_registry(), "classifiers.knn", "metric: l2");
  NodeHarness shape(plugin_registry(), "classifiers.knn", "metric: l2");
  std::vector<TrainingSample> c, s;
  add_object(colour, "chair", 0.50f, 0.50f, 0.04f, "colour", c);
  add_object(colour, "sofa", 0.53f, 0.47f, 0.04f, "colour", c);
  add_object(shape, "chair", 0.20f, 0.80f, 0.02f, "shape", s);
  add_object(shape, "sofa", 0.80f, 0.20f, 0.02f, "shape", s);
  colour.fit(c);
  shape.fit(s);

  // A new view of the sofa.
  const Scores by_colour = classify(colour, vec({0.52f, 0.48f}), "colour");
  const Scores by_shape = classify(shape, vec({0.79f, 0.21f}), "shape");
  REQUIRE(by_colour.labels == std::vector<std::string>{"chair", "sofa"});
  CHECK(by_colour.values == vec({1.0f, 1.0f}));  // a tie: both admit it
  CHECK(by_shape.values == vec({0.0f, 1.0f}));
  CHECK(by_shape.best() == std::vector<std::string>{"sofa"});
  CHECK(by_colour.best().size() == 2);

  // Far from every model: all zeros, read downstream as "unknown".
  const Scores unknown = classify(shape, vec({0.5f, 0.5f}), "shape");
  CHECK(unknown.values == vec({0.0f, 0.0f}));
  CHECK(unknown.best().empty());
  CHECK(unknown.confidence == 0.0f);

  const Json r = shape.node().report();
  CHECK(r["models"].get<int>() == 2);  // one model per object covers its other two views
  CHECK(r["objects"][0]["label"] == "chair");
  CHECK(r["objects"][0]["models"] == 1);
  CHECK(r["objects"][0]["thresholds"].size() == 1);
  CHECK(r["search"] == "kdtree");
  CHECK(r["run"]["queries"] == 2);
  CHECK(r["run"]["unknown"] == 1);
}

TEST_CASE(
    "scoring: margin grades the admitted labels: the tie of figure 6-3 goes to the model the query is deepest in") {
  NodeHarness admitted(plugin_registry(), "classifiers.knn", "metric: l2");
  NodeHarness margin(plugin_registry(), "classifiers.knn", "metric: l2\nscoring: margin");
  std::vector<TrainingSample> a, m;
  add_object(admitted, "chair", 0.50f, 0.50f, 0.04f, "colour", a);
  add_object(admitted, "sofa", 0.53f, 0.47f, 0.04f, "colour", a);
  add_object(margin, "chair", 0.50f, 0.50f, 0.04f, "colour", m);
  add_object(margin, "sofa", 0.53f, 0.47f, 0.04f, "colour", m);
  admitted.fit(a);
  margin.fit(m);
  for (const auto& q : {vec({0.52f, 0.48f}), vec({0.51f, 0.49f}), vec({0.535f, 0.465f}), vec({0.9f, 0.1f})}) {
    const Scores tie = classify(admitted, q, "colour");
    const Scores graded = classify(margin, q, "colour");
    CAPTURE(q.transpose());
    // The same labels score > 0 ...
    for (Eigen::Index k = 0; k < tie.values.size(); ++k) CHECK((tie.values[k] > 0) == (graded.values[k] > 0));
    CHECK(graded.values.maxCoeff() <= 1.0f);
    // ... and the label whose model the query is nearer (relative to its threshold) wins.
    if (tie.best().size() == 2) {
      CHECK(graded.best().size() == 1);
      const float to_chair = (q - vec({0.50f, 0.50f})).norm(), to_sofa = (q - vec({0.53f, 0.47f})).norm();
      CHECK(graded.best().front() == (to_chair < to_sofa ? "chair" : "sofa"));
    }
  }
  CHECK(classify(margin, vec({0.9f, 0.1f}), "colour").best().empty());  // unknown stays unknown
  // The report counts ties as several admitted labels, whatever the scoring.
  CHECK(margin.node().report()["run"]["ties"] == admitted.node().report()["run"]["ties"]);
}

TEST_CASE("the camera-to-object distance comes from the segment centroid") {
  // Two segments; the larger one is the object. The centroid distances 2.0 / 2.05 / 2.5 m make one
  // physical pair (v0, v1), so v0 is kept with threshold 0.1. Had the frame's distance (7 m for
  // all) been used, all three would be physical neighbours and v2 would be kept with 0.4.
  NodeHarness h(plugin_registry(), "classifiers.knn", "metric: l2");
  std::vector<TrainingSample> train;
  const double dist[3] = {2.0, 2.05, 2.5};
  for (int i = 0; i < 3; ++i) {
    SampleInfo info;
    info.id = "v" + std::to_string(i);
    TrainingSample s = h.training_sample(info);
    Segments segs(2);
    segs[0].indices = {0};
    segs[1].indices = {1, 2, 3};
    segs[1].centroid = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(dist[i]));
    s.inputs.add(s.inputs.slot("histograms"),
                 Value::make(Histograms{histogram(vec({9.0f, 9.0f})),
                                        histogram(vec({i == 2 ? 0.4f : 0.1f * static_cast<float>(i), 0.0f}))}));
    s.inputs.add(s.inputs.slot("segments"), Value::make(segs));
    s.inputs.add(s.inputs.slot("frame"), Value::make(labelled_frame("box", 0.0, 7.0)));
    train.push_back(std::move(s));
  }
  h.fit(train);
  const Json r = h.node().report();
  REQUIRE(r["models"] == 1);
  // v0 and v1 are physical neighbours (threshold 0.1 each); v2 has none (threshold 0).
  CHECK(r["objects"][0]["thresholds"][0].get<double>() == doctest::Approx(0.1));
  CHECK(r["objects"][0]["examples"] == 3);
  CHECK(classify(h, vec({0.05f, 0.0f})).values[0] == 1.0f);
  CHECK(classify(h, vec({9.0f, 9.0f})).values[0] == 0.0f);  // the clutter segment was not learnt
}

TEST_CASE("save and load give identical scores; kd-tree and scan nodes agree") {
  std::mt19937 rng(5);
  NodeHarness h(plugin_registry(), "classifiers.knn", "metric: squared_chord");
  NodeHarness scan(plugin_registry(), "classifiers.knn", "metric: squared_chord\nsearch: scan");
  std::vector<TrainingSample> train, train_scan;
  for (int o = 0; o < 4; ++o) {
    const Eigen::VectorXf base = random_histogram(rng, 16);
    for (int v = 0; v < 12; ++v) {
      Eigen::VectorXf x = base + 0.01f * random_histogram(rng, 16) * static_cast<float>(v % 4);
      x /= x.sum();
      const std::string label = "object" + std::to_string(o), id = label + "_" + std::to_string(v);
      const double angle = (v / 4) * 1.0471975511965976, distance = 1.0 + 0.05 * (v % 4);
      train.push_back(training_sample(h, id, x, label, angle, distance));
      train_scan.push_back(training_sample(scan, id, x, label, angle, distance));
    }
  }
  h.fit(train);
  scan.fit(train_scan);
  const std::string state = state_of(h);
  CHECK(state == state_of(scan));  // the same models either way
  NodeHarness loaded(plugin_registry(), "classifiers.knn", "metric: squared_chord");
  load_state(loaded, state);
  CHECK(state_of(loaded) == state);
  std::size_t known = 0;
  for (int q = 0; q < 60; ++q) {
    Eigen::VectorXf x =
        q % 2 ? random_histogram(rng, 16)
              : train[static_cast<std::size_t>(q) % train.size()].inputs.get<Histograms>("histograms")[0].bins;
    const Scores a = classify(h, x), b = classify(loaded, x), c = classify(scan, x);
    CHECK(a.values == b.values);
    CHECK(a.values == c.values);
    known += a.values.sum() > 0;
  }
  CHECK(known >= 10);  // the comparisons covered recognised views
}

TEST_CASE("corrupt or mismatched knn state is a clear data error") {
  NodeHarness h(plugin_registry(), "classifiers.knn", "metric: l2");
  std::vector<TrainingSample> train;
  add_object(h, "a", 0.1f, 0.1f, 0.01f, "toy", train);
  add_object(h, "b", 0.9f, 0.9f, 0.01f, "toy", train);
  h.fit(train);
  const std::string state = state_of(h);

  auto load_error = [](const std::string& params, const std::string& bytes) -> std::string {
    NodeHarness n(plugin_registry(), "classifiers.knn", params);
    try {
      load_state(n, bytes);
    } catch (const Error& e) {
      return e.message();
    }
    return "";
  };
  CHECK(load_error("metric: l2", state.substr(0, state.size() - 3)).find("truncated") != std::string::npos);
  CHECK(load_error("metric: l2", "garbage that is not a state").find("bad magic") != std::string::npos);
  std::string other_version = state;
  other_version[8] = 9;  // the version field follows the 8-byte magic
  CHECK(load_error("metric: l2", other_version).find("format version 9") != std::string::npos);
  CHECK(load_error("metric: l2", state + "x").find("unexpected bytes") != std::string::npos);
  CHECK(load_error("metric: chi2", state).find("metric 'l2'") != std::string::npos);
  CHECK(load_error("metric: l2\nphysical_threshold: 0.2", state).find("physical_threshold") != std::string::npos);

  // A histogram of another size at run time.
  h.input("histograms", Value::make(Histograms{histogram(vec({0.1f, 0.2f, 0.7f}))}));
  try {
    h.process();
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.message().find("does not match the models") != std::string::npos);
  }
}

TEST_CASE("incremental learning adds an object and leaves the others byte-identical (§7.6.2)") {
  TempDir dir("homesight-knn-store");
  const std::string store = dir / "models";
  NodeHarness first(plugin_registry(), "classifiers.knn", "metric: l2\nmodels_dir: " + store);
  std::vector<TrainingSample> train;
  add_object(first, "chair", 0.1f, 0.9f, 0.01f, "toy", train);
  add_object(first, "sofa", 0.9f, 0.1f, 0.01f, "toy", train);
  first.fit(train);
  namespace fs = std::filesystem;
  REQUIRE(fs::exists(store + "/manifest.json"));
  const std::string chair = read_file(store + "/objects/0000.bin"), sofa = read_file(store + "/objects/0001.bin");
  const auto chair_time = fs::last_write_time(store + "/objects/0000.bin");
  Json manifest = Json::parse(read_file(store + "/manifest.json"));
  CHECK(manifest["labels"] == Json::array({"chair", "sofa"}));
  CHECK(manifest["metric"] == "l2");
  CHECK(manifest["objects"][0]["models"][0]["sample"] == "chair_1");

  // A new object, learnt from unlabelled views (--label), on its own examples.
  NodeHarness learn(plugin_registry(), "classifiers.knn",
                    "metric: l2\nstart_from: " + store + "\nmodels_dir: " + store + "\nlabel: lamp");
  std::vector<TrainingSample> lamp;
  add_object(learn, "", 0.5f, 0.5f, 0.01f, "toy", lamp);
  learn.fit(lamp);
  CHECK(read_file(store + "/objects/0000.bin") == chair);
  CHECK(read_file(store + "/objects/0001.bin") == sofa);
  CHECK(fs::last_write_time(store + "/objects/0000.bin") == chair_time);  // not even rewritten
  REQUIRE(fs::exists(store + "/objects/0002.bin"));
  manifest = Json::parse(read_file(store + "/manifest.json"));
  CHECK(manifest["labels"] == Json::array({"chair", "sofa", "lamp"}));
  const Scores s = classify(learn, vec({0.5f, 0.5f}));
  CHECK(s.best() == std::vector<std::string>{"lamp"});
  CHECK(classify(learn, vec({0.1f, 0.9f})).best() == std::vector<std::string>{"chair"});

  // The stored directory reloads into a node that learns nothing new.
  NodeHarness reuse(plugin_registry(), "classifiers.knn", "metric: l2\nstart_from: " + store);
  reuse.fit({});
  CHECK(state_of(reuse) == state_of(learn));

  // Novelty: the lamp is known now, a new thing is not.
  NodeHarness novelty(plugin_registry(), "classifiers.novelty");
  auto answer = [&](const Eigen::VectorXf& x) {
    learn.input("histograms", Value::make(Histograms{histogram(x)}));
    novelty.input("scores", learn.process().get("scores"));
    return novelty.process().get<ScoresList>("novelty").at(0);
  };
  CHECK(answer(vec({0.5f, 0.5f})).values[0] == 0.0f);
  const Scores n = answer(vec({0.3f, 0.3f}));
  CHECK(n.labels == std::vector<std::string>{"novel"});
  CHECK(n.values[0] == 1.0f);
  CHECK(novelty.node().report()["novel"] == 1);
}

TEST_CASE("a damaged model store names the file") {
  TempDir dir("homesight-knn-bad");
  const std::string store = dir / "models";
  NodeHarness h(plugin_registry(), "classifiers.knn", "metric: l2\nmodels_dir: " + store);
  std::vector<TrainingSample> train;
  add_object(h, "a", 0.1f, 0.1f, 0.01f, "toy", train);
  add_object(h, "b", 0.9f, 0.9f, 0.01f, "toy", train);
  h.fit(train);
  const std::string manifest = read_file(store + "/manifest.json");
  const std::string object = read_file(store + "/objects/0001.bin");

  auto error_of = [&]() -> std::string {
    NodeHarness n(plugin_registry(), "classifiers.knn", "metric: l2\nstart_from: " + store);
    try {
      n.fit({});
    } catch (const Error& e) {
      CHECK(e.category() == ErrorCategory::Data);
      return e.message();
    }
    return "";
  };
  CHECK(error_of().empty());  // intact

  write_file(store + "/manifest.json", "{ not json");
  CHECK(error_of().find("manifest.json: bad JSON") != std::string::npos);
  Json m = Json::parse(manifest);
  m["version"] = 7;
  write_file(store + "/manifest.json", m.dump());
  CHECK(error_of().find("model store version 7") != std::string::npos);
  m = Json::parse(manifest);
  m["objects"][1]["models"].push_back(m["objects"][1]["models"][0]);  // one model more than the file
  write_file(store + "/manifest.json", m.dump());
  CHECK(error_of().find("objects/0001.bin: holds 1 × 2 histograms, the manifest says 2 × 2") != std::string::npos);
  m = Json::parse(manifest);
  m["objects"][0].erase("label");
  write_file(store + "/manifest.json", m.dump());
  CHECK(error_of().find("malformed manifest") != std::string::npos);

  write_file(store + "/manifest.json", manifest);
  write_file(store + "/objects/0001.bin", object.substr(0, object.size() - 2));
  CHECK(error_of().find("objects/0001.bin: truncated") != std::string::npos);
  std::filesystem::remove(store + "/objects/0001.bin");
  CHECK(error_of().find("objects/0001.bin: missing") != std::string::npos);
  CHECK(error_of().find("object 'b'") != std::string::npos);
  NodeHarness n(plugin_registry(), "classifiers.knn", "metric: l2\nstart_from: " + dir / "nowhere");
  CHECK_THROWS_WITH_AS(n.fit({}), doctest::Contains("manifest.json: missing"), Error);
}
