// classifiers.knn's extensions of §6.3: every view a model (selection: all), the distance-ratio
// answer (scoring: ratio) and thresholds capped by the other objects' views (exclusive).
#include "classifier_fixtures.h"

using namespace homesight;
using namespace homesight::test;

namespace {

// Three views per object at one angle, 4 cm apart (physical neighbours of each other).
void add_object(NodeHarness& h, const std::string& label, std::vector<float> xs, float y,
                std::vector<TrainingSample>& out) {
  for (std::size_t i = 0; i < xs.size(); ++i)
    out.push_back(training_sample(h, label + "_" + std::to_string(i), vec({xs[i], y}), label, 0.0,
                                  1.0 + 0.04 * double(i), "shape"));
}

}  // namespace

TEST_CASE("scoring: ratio answers the nearest object only when the next object is clearly farther") {
  NodeHarness h(plugin_registry(), "classifiers.knn", "metric: l2\nselection: all\nscoring: ratio\nratio: 0.5");
  std::vector<TrainingSample> t;
  add_object(h, "chair", {0.10f, 0.12f, 0.14f}, 0.5f, t);
  add_object(h, "sofa", {0.80f, 0.82f, 0.84f}, 0.5f, t);
  h.fit(t);
  CHECK(h.node().report()["models"] == 6);  // selection: all keeps every view

  // Near the chair: d1 = 0.01, d2 = 0.67 (the sofa at 0.80) → score 1 - (0.01/0.67)/0.5.
  const Scores chair = classify(h, vec({0.13f, 0.5f}), "shape");
  REQUIRE(chair.labels == std::vector<std::string>{"chair", "sofa"});
  CHECK(chair.best() == std::vector<std::string>{"chair"});
  CHECK(chair.values[0] == doctest::Approx(1.0 - (0.01 / 0.67) / 0.5).epsilon(1e-4));
  CHECK(chair.values[1] == 0.0f);  // only the nearest label scores

  // Half-way: d1/d2 ≈ 1, no answer.
  const Scores between = classify(h, vec({0.47f, 0.5f}), "shape");
  CHECK(between.best().empty());
  // Nearer the sofa but not clearly: d1 = 0.2, d2 = 0.46, ratio 0.43 < 0.5 → sofa, weakly.
  const Scores weak = classify(h, vec({0.60f, 0.5f}), "shape");
  CHECK(weak.best() == std::vector<std::string>{"sofa"});
  CHECK(weak.values[1] < 0.2f);
}

TEST_CASE("exclusive caps each model's threshold at its distance to another object's nearest view") {
  // The chair's third view is an outlier, 0.5 away from its physical neighbours: eq. 6.2 gives
  // the chair's models thresholds ≥ 0.5, wide enough to admit the sofa 0.3 away.
  const char* base = "metric: l2\nselection: all\n";
  NodeHarness thesis(plugin_registry(), "classifiers.knn", base);
  NodeHarness capped(plugin_registry(), "classifiers.knn", std::string(base) + "exclusive: 1.0");
  for (NodeHarness* h : {&thesis, &capped}) {
    std::vector<TrainingSample> t;
    add_object(*h, "chair", {0.10f, 0.12f, 0.62f}, 0.5f, t);
    add_object(*h, "sofa", {0.42f, 0.43f, 0.44f}, 0.5f, t);
    h->fit(t);
  }
  const Scores tie = classify(thesis, vec({0.43f, 0.5f}), "shape");
  CHECK(tie.best().size() == 2);  // the chair's wide thresholds admit the sofa's view
  const Scores sofa = classify(capped, vec({0.43f, 0.5f}), "shape");
  CHECK(sofa.best() == std::vector<std::string>{"sofa"});
  // No capped chair model reaches the sofa's nearest view.
  const Json r = capped.node().report();
  for (const auto& t : r["objects"][0]["thresholds"]) CHECK(t.get<double>() <= 0.32 + 1e-6);
}

TEST_CASE("scoring: nearest_labels grades the k labels whose nearest views are nearest") {
  NodeHarness h(plugin_registry(), "classifiers.knn",
                "metric: l2\nselection: all\nscoring: nearest_labels\nnearest_labels: 2");
  std::vector<TrainingSample> t;
  add_object(h, "chair", {0.10f, 0.12f}, 0.5f, t);
  add_object(h, "sofa", {0.50f, 0.52f}, 0.5f, t);
  add_object(h, "table", {0.90f, 0.92f}, 0.5f, t);
  h.fit(t);
  const Scores s = classify(h, vec({0.60f, 0.5f}), "shape");
  REQUIRE(s.labels == std::vector<std::string>{"chair", "sofa", "table"});
  CHECK(s.values[1] == 1.0f);  // sofa nearest
  CHECK(s.values[2] == 0.5f);  // then the table
  CHECK(s.values[0] == 0.0f);  // the chair is third of k = 2
}

TEST_CASE("output nearest: the nearest_labels ranking from the same scan as the ratio answer") {
  NodeHarness h(plugin_registry(), "classifiers.knn", "metric: l2\nselection: all\nscoring: ratio\nnearest_labels: 2");
  std::vector<TrainingSample> t;
  add_object(h, "chair", {0.10f, 0.12f}, 0.5f, t);
  add_object(h, "sofa", {0.50f, 0.52f}, 0.5f, t);
  add_object(h, "table", {0.90f, 0.92f}, 0.5f, t);
  h.fit(t);
  h.input("histograms", Value::make(Histograms{histogram(vec({0.60f, 0.5f}), "shape")}));
  const PortValues out = h.process();
  // The ratio answer: d1 = 0.08 (sofa), d2 = 0.30 (table).
  const Scores& answer = out.get<ScoresList>("scores").at(0);
  CHECK(answer.best() == std::vector<std::string>{"sofa"});
  const Scores& nearest = out.get<ScoresList>("nearest").at(0);
  REQUIRE(nearest.labels == answer.labels);
  CHECK(nearest.values[1] == 1.0f);
  CHECK(nearest.values[2] == 0.5f);
  CHECK(nearest.values[0] == 0.0f);
  CHECK(nearest.confidence == 1.0f);

  // The thresholded scorings search within thresholds and give no ranking.
  NodeHarness admitted(plugin_registry(), "classifiers.knn", "metric: l2\nselection: all");
  std::vector<TrainingSample> u;
  add_object(admitted, "chair", {0.10f, 0.12f}, 0.5f, u);
  admitted.fit(u);
  admitted.input("histograms", Value::make(Histograms{histogram(vec({0.11f, 0.5f}), "shape")}));
  CHECK_FALSE(admitted.process().has("nearest"));
}

TEST_CASE("nearest_gap: the nearest labels score only when a few are set apart from the rest") {
  // Two chairs of one shape (0.10, 0.14), a sofa far off (0.80), a table farther (0.95).
  NodeHarness h(plugin_registry(), "classifiers.knn",
                "metric: l2\nselection: all\nscoring: ratio\nnearest_labels: 3\nnearest_gap: 0.5");
  std::vector<TrainingSample> t;
  add_object(h, "chair_red", {0.10f, 0.101f}, 0.5f, t);
  add_object(h, "chair_blue", {0.14f, 0.141f}, 0.5f, t);
  add_object(h, "sofa", {0.80f, 0.801f}, 0.5f, t);
  add_object(h, "table", {0.95f, 0.951f}, 0.5f, t);
  h.fit(t);
  auto nearest = [&](float x) {
    h.input("histograms", Value::make(Histograms{histogram(vec({x, 0.5f}), "shape")}));
    return h.process().get<ScoresList>("nearest").at(0);
  };
  // Between the chairs: d = 0.02, 0.02, 0.68 → the two chairs are set apart (0.02/0.68 < 0.5),
  // so the 3 nearest labels score as without a gap ratio: which of them it is, another feature
  // decides.
  Scores chairs = nearest(0.12f);
  REQUIRE(chairs.labels == std::vector<std::string>{"chair_blue", "chair_red", "sofa", "table"});
  CHECK(chairs.values[0] > 0.0f);
  CHECK(chairs.values[1] > 0.0f);
  CHECK(chairs.values[2] > 0.0f);
  CHECK(chairs.values[3] == 0.0f);
  // Unlike every object, far from all (d = 0.33, 0.33, 0.37, 0.48; no d1/d(k+1) < 0.5 for k ≤ 3):
  // no labels, so a colour pick among them answers unknown.
  Scores none = nearest(0.47f);
  CHECK(none.values.maxCoeff() == 0.0f);
  CHECK(none.confidence == 0.0f);
  // Without a gap ratio the ranking always holds nearest_labels labels.
  NodeHarness plain(plugin_registry(), "classifiers.knn",
                    "metric: l2\nselection: all\nscoring: ratio\nnearest_labels: 3");
  std::vector<TrainingSample> u;
  add_object(plain, "chair_red", {0.10f, 0.101f}, 0.5f, u);
  add_object(plain, "chair_blue", {0.14f, 0.141f}, 0.5f, u);
  add_object(plain, "sofa", {0.80f, 0.801f}, 0.5f, u);
  add_object(plain, "table", {0.95f, 0.951f}, 0.5f, u);
  plain.fit(u);
  plain.input("histograms", Value::make(Histograms{histogram(vec({0.47f, 0.5f}), "shape")}));
  CHECK((plain.process().get<ScoresList>("nearest").at(0).values.array() > 0.0f).count() == 3);
}
