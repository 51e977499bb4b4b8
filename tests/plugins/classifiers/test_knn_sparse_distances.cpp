// classifiers.knn on a training set whose camera distances are too sparse for physical_threshold
// (the simulator's small offline preset: 5 views per angle, ~0.75 m apart, physical_threshold
// 0.10 m). Eq. 6.2 over an empty set of physical neighbours is 0, as in the thesis' figure 6-2 toy
// (views A and B): such a model admits only its own histogram, so every online view is unknown.
// The report must say so (zero_threshold_models, warning); dense distances (the thesis' sampling)
// give thresholds and answers.
#include "classifier_fixtures.h"

using namespace homesight;
using namespace homesight::test;

namespace {

// One object, `angles` viewing angles; per angle one view at each distance in `distances`, the
// histogram drifting with distance (0.05 per metre) and angle.
std::vector<TrainingSample> views(NodeHarness& h, const std::string& label, float base,
                                  const std::vector<double>& distances, int angles) {
  std::vector<TrainingSample> out;
  for (int a = 0; a < angles; ++a)
    for (std::size_t k = 0; k < distances.size(); ++k) {
      const float drift = 0.05f * static_cast<float>(distances[k]) + 0.01f * static_cast<float>(a);
      out.push_back(training_sample(h, label + "_a" + std::to_string(a) + "_v" + std::to_string(k),
                                    vec({base + drift, 1.0f - base - drift}), label, 60.0 * a, distances[k]));
    }
  return out;
}

}  // namespace

TEST_CASE("sparse camera distances: every threshold 0, every query unknown, and the report says why") {
  NodeHarness h(plugin_registry(), "classifiers.knn", "metric: l2");
  const std::vector<double> sparse = {1.11, 1.83, 2.61, 3.38, 4.02};  // the small offline preset
  auto train = views(h, "box", 0.2f, sparse, 2);
  auto chair = views(h, "chair", 0.6f, sparse, 2);
  train.insert(train.end(), chair.begin(), chair.end());
  h.fit(train);

  const Json r = h.node().report();
  CHECK(r["search_radius"].get<double>() == 0.0);
  CHECK(r["zero_threshold_models"].get<std::size_t>() == r["models"].get<std::size_t>());
  REQUIRE(r.contains("warning"));
  CHECK(r["warning"].get<std::string>().find("physical neighbour") != std::string::npos);
  // A view between two training distances of the box: unknown (all zeros).
  const Scores s = classify(h, vec({0.2f + 0.05f * 2.2f, 1.0f - 0.2f - 0.05f * 2.2f}));
  CHECK(s.values == vec({0.0f, 0.0f}));
  CHECK(s.best().empty());
}

TEST_CASE("dense camera distances (physical neighbours within 0.10 m) admit new views") {
  NodeHarness h(plugin_registry(), "classifiers.knn", "metric: l2");
  std::vector<double> dense;
  for (int k = 0; k <= 33; ++k) dense.push_back(1.0 + 0.09 * k);  // 1–4 m every 9 cm, as the full preset
  auto train = views(h, "box", 0.2f, dense, 2);
  auto chair = views(h, "chair", 0.6f, dense, 2);
  train.insert(train.end(), chair.begin(), chair.end());
  h.fit(train);

  const Json r = h.node().report();
  CHECK(r["search_radius"].get<double>() > 0.0);
  CHECK(r["zero_threshold_models"].get<std::size_t>() == 0);
  CHECK_FALSE(r.contains("warning"));
  // New views of the box between the training distances (angle 0): most are recognised, as the box
  // only; none is taken for the chair.
  int box = 0, chair_answers = 0;
  for (int k = 0; k < 30; ++k) {
    const float drift = 0.05f * (1.045f + 0.09f * static_cast<float>(k));
    const Scores s = classify(h, vec({0.2f + drift, 1.0f - 0.2f - drift}));
    box += s.best() == std::vector<std::string>{"box"};
    chair_answers += score_of(s, "chair") > 0.0f;
  }
  CHECK(box >= 20);
  CHECK(chair_answers == 0);
}
