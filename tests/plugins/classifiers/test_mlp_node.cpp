// classifiers.mlp as a node: concatenated features, training views, persistence, the §5.6
// protocol.
#include <fstream>

#include "classifier_fixtures.h"
#include "algorithms/mlp_model.h"

using namespace homesight;
using namespace homesight::test;

namespace {

// Two features per view: a "shape" of 6 bins whose peak says the class, and a noisy "colour" of 4.
struct Toy {
  Eigen::VectorXf shape, colour;
  std::string label;
};

std::vector<Toy> toy_views(int per_class, std::uint32_t seed) {
  const std::vector<std::string> labels = {"chair", "lamp", "sofa"};
  std::mt19937 rng(seed);
  std::vector<Toy> out;
  for (int i = 0; i < per_class; ++i)
    for (int c = 0; c < 3; ++c) {
      Toy t;
      t.shape = 0.2f * random_histogram(rng, 6, 0.0);
      t.shape[2 * c] += 0.5f;
      t.shape[2 * c + 1] += 0.3f;
      t.shape /= t.shape.sum();
      t.colour = random_histogram(rng, 4, 0.0);
      t.label = labels[static_cast<std::size_t>(c)];
      out.push_back(t);
    }
  return out;
}

TrainingSample sample_of(NodeHarness& h, const Toy& t, const std::string& id) {
  SampleInfo info;
  info.id = id;
  TrainingSample s = h.training_sample(info);
  s.inputs.add(s.inputs.slot("histograms"), Value::make(Histograms{histogram(t.shape, "shape")}));
  s.inputs.add(s.inputs.slot("histograms"), Value::make(Histograms{histogram(t.colour, "colour")}));
  s.inputs.add(s.inputs.slot("frame"), Value::make(labelled_frame(t.label)));
  return s;
}

std::vector<TrainingSample> training_set(NodeHarness& h, const std::vector<Toy>& views) {
  std::vector<TrainingSample> out;
  for (std::size_t i = 0; i < views.size(); ++i) out.push_back(sample_of(h, views[i], "s" + std::to_string(i)));
  return out;
}

Scores predict(NodeHarness& h, const Toy& t) {
  h.input("histograms", Value::make(Histograms{histogram(t.shape, "shape")}));
  h.input("histograms", Value::make(Histograms{histogram(t.colour, "colour")}));
  h.input("frame", Value::make(labelled_frame(t.label)));
  auto out = h.process();
  return out.get<ScoresList>("scores").at(0);
}

}  // namespace

TEST_CASE("the network learns a separable toy from concatenated features") {
  NodeHarness h(plugin_registry(), "classifiers.mlp", "hidden: 10\nseed: 3");
  h.fit(training_set(h, toy_views(40, 1)));
  std::size_t right = 0;
  const auto test = toy_views(20, 2);
  for (const auto& t : test) {
    const Scores s = predict(h, t);
    REQUIRE(s.labels == std::vector<std::string>{"chair", "lamp", "sofa"});
    CHECK(s.values.sum() == doctest::Approx(1.0));  // softmax
    CHECK(s.confidence == doctest::Approx(s.values.maxCoeff()));
    right += s.best() == std::vector<std::string>{t.label};
  }
  CHECK(right == test.size());
  const Json r = h.node().report();
  CHECK(r["inputs"] == "shape 6 + colour 4");
  CHECK(r["networks"].size() == 1);
  CHECK(r["networks"][0]["validation_accuracy"] == 1.0);
  CHECK(r["run"]["labelled_views"] == test.size());
  CHECK(r["run"]["mean_accuracy"] == 1.0);
}

TEST_CASE("the §5.6 protocol: folds × inits networks, measures averaged") {
  NodeHarness h(plugin_registry(), "classifiers.mlp", "hidden: 6\nfolds: 2\ninits: 2\nmax_epochs: 60");
  h.fit(training_set(h, toy_views(30, 4)));
  const Json r = h.node().report();
  REQUIRE(r["networks"].size() == 4);
  CHECK(r["networks"][0]["fold"] == 0);
  CHECK(r["networks"][1]["init"] == 1);
  CHECK(r["networks"][2]["fold"] == 1);
  double mean = 0;
  for (const auto& n : r["networks"]) mean += n["validation_accuracy"].get<double>() / 4;
  CHECK(r["mean_validation_accuracy"].get<double>() == doctest::Approx(mean));
  // Different splits and initialisations give different networks.
  CHECK(r["networks"][0]["validation_mse"] != r["networks"][3]["validation_mse"]);
  // A state of 4 networks does not load into a node configured for 1.
  std::string state = state_of(h);
  NodeHarness one(plugin_registry(), "classifiers.mlp", "hidden: 6");
  CHECK_THROWS_WITH_AS(load_state(one, state), doctest::Contains("4 networks"), Error);
}

TEST_CASE("training is deterministic for a seed; save and load give identical scores") {
  const auto views = toy_views(30, 7);
  NodeHarness a(plugin_registry(), "classifiers.mlp", "hidden: 8\nseed: 5\nthreads: 1");
  NodeHarness b(plugin_registry(), "classifiers.mlp", "hidden: 8\nseed: 5\nthreads: 2");
  NodeHarness c(plugin_registry(), "classifiers.mlp", "hidden: 8\nseed: 6");
  a.fit(training_set(a, views));
  b.fit(training_set(b, views));
  c.fit(training_set(c, views));
  // The state holds weights, standardisation and training summary, no wall times: the same
  // seed gives the same bytes for any thread count.
  const std::string sa = state_of(a), sb = state_of(b), sc = state_of(c);
  CHECK(sa == sb);
  CHECK(sa != sc);
  CHECK(a.node().report()["timing"]["train_ms"].size() ==
        a.node().report()["networks"].size());  // the timing is still reported, apart
  NodeHarness loaded(plugin_registry(), "classifiers.mlp", "hidden: 8");
  load_state(loaded, sa);
  CHECK(state_of(loaded) == sa);
  bool differs = false;
  for (const auto& t : toy_views(10, 8)) {
    const Scores x = predict(a, t), y = predict(b, t), z = predict(loaded, t), w = predict(c, t);
    CHECK(x.values == y.values);
    CHECK(x.values == z.values);
    differs |= x.values != w.values;
  }
  CHECK(differs);
}

TEST_CASE("corrupt or mismatched network state is a clear error") {
  NodeHarness h(plugin_registry(), "classifiers.mlp", "hidden: 8");
  h.fit(training_set(h, toy_views(20, 9)));
  const std::string state = state_of(h);
  auto load_error = [](const std::string& params, const std::string& bytes) -> std::string {
    NodeHarness n(plugin_registry(), "classifiers.mlp", params);
    try {
      load_state(n, bytes);
    } catch (const Error& e) {
      CHECK(e.category() == ErrorCategory::Data);
      return e.message();
    }
    return "";
  };
  CHECK(load_error("hidden: 8", state).empty());
  CHECK(load_error("hidden: 8", state.substr(0, state.size() / 2)).find("classifiers.mlp state: truncated") !=
        std::string::npos);
  CHECK(load_error("hidden: 8", "HSKNNST\0......").find("bad magic") != std::string::npos);
  std::string v2 = state;
  v2[8] = 2;
  CHECK(load_error("hidden: 8", v2).find("format version 2, this build reads version 1") != std::string::npos);
  CHECK(load_error("hidden: 16", state).find("8 hidden units, this node is configured for 16") != std::string::npos);

  // Histograms of another layout at run time.
  h.input("histograms", Value::make(Histograms{histogram(vec({0.5f, 0.5f}), "shape")}));
  h.input("histograms", Value::make(Histograms{histogram(vec({0.25f, 0.25f, 0.25f, 0.25f}), "colour")}));
  CHECK_THROWS_WITH_AS(
      h.process(),
      doctest::Contains("histograms are shape 2 + colour 4, the network was trained on shape 6 + colour 4"), Error);
  // An untrained node says so.
  NodeHarness fresh(plugin_registry(), "classifiers.mlp");
  fresh.input("histograms", Value::make(Histograms{histogram(vec({1.0f}))}));
  CHECK_THROWS_WITH_AS(fresh.process(), doctest::Contains("no trained network"), Error);
  // One label is not a classification problem.
  NodeHarness single(plugin_registry(), "classifiers.mlp");
  std::vector<TrainingSample> same;
  for (int i = 0; i < 5; ++i) {
    Toy t{vec({1.0f}), vec({1.0f}), "only"};
    same.push_back(sample_of(single, t, "x" + std::to_string(i)));
  }
  CHECK_THROWS_WITH_AS(single.fit(same), doctest::Contains("at least 2"), Error);
}

TEST_CASE("export writes the rows the networks learnt, and the run views' rows") {
  TempDir dir("homesight-mlp-export");
  const std::string path = dir.path() + "/set.bin";
  const auto views = toy_views(30, 9);
  NodeHarness h(plugin_registry(), "classifiers.mlp",
                "hidden: 6\nfolds: 2\ninits: 2\nmax_epochs: 40\nseed: 3\nexport: " + path);
  h.fit(training_set(h, views));
  std::ifstream is(path, std::ios::binary);
  classifiers::MlpTrainingSet set = classifiers::MlpTrainingSet::read(is, path);
  REQUIRE(set.x.rows() == 90);
  CHECK(set.x.cols() == 10);
  CHECK(set.labels == std::vector<std::string>{"chair", "lamp", "sofa"});
  REQUIRE(set.blocks.size() == 2);
  CHECK(set.blocks[1].feature == "colour");
  CHECK(set.x.row(4).head(6) == views[4].shape.transpose());
  CHECK(set.y[4] == 1);  // lamp
  // Training the exported rows as the node does gives the node's networks, byte for byte.
  classifiers::MlpTrainSettings settings;
  settings.hidden = 6;
  settings.max_epochs = 40;
  classifiers::MlpModel m = classifiers::train_mlp_model(std::move(set), 2, 2, 3, settings);
  m.networks.front().summary["skipped_samples"] = 0;
  std::ostringstream os;
  m.write(os);
  CHECK(os.str() == state_of(h));
  // Each labelled run view appends its label index and raw row.
  for (int i = 0; i < 3; ++i) predict(h, views[static_cast<std::size_t>(i)]);
  CHECK(std::filesystem::file_size(path + ".test") == 3 * (sizeof(std::int32_t) + 10 * sizeof(float)));
}

TEST_CASE("the protocol's networks trained side by side are those trained one after another") {
  const auto views = toy_views(30, 11);
  std::vector<std::string> states;
  for (const char* threads : {"1", "2", "3", "5"}) {
    NodeHarness h(plugin_registry(), "classifiers.mlp",
                  std::string("hidden: 6\nfolds: 2\ninits: 2\nmax_epochs: 30\nthreads: ") + threads);
    h.fit(training_set(h, views));
    states.push_back(state_of(h));
  }
  for (const auto& s : states) CHECK(s == states.front());
}
