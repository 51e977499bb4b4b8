// fusion.mean and fusion.product: real-valued score fusion with optional weights.
#include "fusion_fixtures.h"

using namespace homesight;
using namespace homesight::fusiontest;

namespace {
const std::vector<std::string> kLabels = {"a", "b", "c"};
Scores run(const std::string& type, const std::string& params, const std::vector<Scores>& in) {
  NodeHarness h(test::plugin_registry(), type, params);
  for (const Scores& s : in) h.input("scores", Value::make(ScoresList{s}));
  return h.process().get<ScoresList>("scores").at(0);
}
}  // namespace

TEST_CASE("mean of two softmax outputs, then weighted") {
  const Scores net1 = scores(kLabels, {0.6f, 0.3f, 0.1f}), net2 = scores(kLabels, {0.2f, 0.7f, 0.1f});
  const Scores m = run("fusion.mean", "", {net1, net2});
  CHECK(m.values[0] == doctest::Approx(0.4));
  CHECK(m.values[1] == doctest::Approx(0.5));
  CHECK(m.best() == std::vector<std::string>{"b"});
  const Scores w = run("fusion.mean", "weights: [3, 1]", {net1, net2});
  CHECK(w.values[0] == doctest::Approx((3 * 0.6 + 0.2) / 4));
  CHECK(w.best() == std::vector<std::string>{"a"});
  CHECK(w.confidence == doctest::Approx(0.5));
}

TEST_CASE("a network and a nearest-neighbour vote: the vote settles the network's doubt") {
  const Scores net = scores(kLabels, {0.45f, 0.40f, 0.15f});
  const Scores knn = scores({"b", "c"}, {1, 0});  // a different label set: a scores 0 there
  const Scores m = run("fusion.mean", "", {net, knn});
  CHECK(m.labels == kLabels);
  CHECK(m.best() == std::vector<std::string>{"b"});
  const Scores p = run("fusion.product", "", {net, knn});
  CHECK(p.best() == std::vector<std::string>{"b"});
  CHECK(p.values.sum() == doctest::Approx(1.0));
  // b: 0.40 · 1 against a: 0.45 · 1e-3 (epsilon)
  CHECK(p.values[1] / p.values[0] == doctest::Approx(0.40 / (0.45 * 1e-3)).epsilon(1e-3));
}

TEST_CASE("product: weights are exponents; all-zero inputs are unknown") {
  const Scores x = scores(kLabels, {0.5f, 0.25f, 0.25f}), y = scores(kLabels, {0.25f, 0.5f, 0.25f});
  const Scores p = run("fusion.product", "weights: [2, 1]", {x, y});
  // a: 0.25·0.25, b: 0.0625·0.5, c: 0.0625·0.25 -> normalised
  const double a = 0.0625 * 0.25 / 0.25, b = 0.0625 * 0.5, c = 0.0625 * 0.25, z = a + b + c;
  CHECK(p.values[0] == doctest::Approx(a / z));
  CHECK(p.values[1] == doctest::Approx(b / z));
  CHECK(p.values[2] == doctest::Approx(c / z));
  const Scores zero = scores(kLabels, {0, 0, 0});
  const Scores u = run("fusion.product", "", {zero, zero});
  CHECK(u.best().empty());
  CHECK(u.confidence == 0.0f);
}

TEST_CASE("weights must match the wired inputs") {
  NodeHarness h(test::plugin_registry(), "fusion.mean", "weights: [1, 2, 3]");
  h.input("scores", Value::make(ScoresList{scores(kLabels, {1, 0, 0})}));
  try {
    h.process();
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.param() == "weights");
    CHECK(e.node() == "fusion.mean");
  }
  CHECK_THROWS_WITH_AS(NodeHarness(test::plugin_registry(), "fusion.product", "weights: [-1]"),
                       doctest::Contains("weights"), ConfigErrors);
}
