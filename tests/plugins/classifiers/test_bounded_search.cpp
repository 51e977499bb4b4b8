// Bounded search (thesis §6.3.3): the FLANN kd-tree path gives exactly the exact scan's answers.
#include "classifier_fixtures.h"
#include "classifier_internals.h"

using namespace homesight;
using namespace homesight::classifiers;

namespace {

std::shared_ptr<DistanceMetric> plugin_metric(const std::string& name) {
  auto m = std::dynamic_pointer_cast<DistanceMetric>(test::plugin_registry().create_component("metric", name));
  REQUIRE_MESSAGE(m, "the metrics plugin has no metric " << name);
  return m;
}

}  // namespace

TEST_CASE("kd-tree and exact scan agree on random data for the thesis' metrics") {
  for (const std::string name : {"l2", "chi2", "jeffreys", "squared_chord", "l1"}) {
    CAPTURE(name);
    auto metric = plugin_metric(name);
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const int models = 400, bins = 48;
    // Groups of four near-identical models (views of one object), so some queries fall inside
    // several models' thresholds.
    auto perturbed = [&](Eigen::VectorXf h, float amplitude = 1.0f) {
      for (int b = 0; b < bins; ++b) h[b] = std::max(0.0f, h[b] + amplitude * 0.004f * (u(rng) - 0.5f));
      return Eigen::VectorXf(h / h.sum());
    };
    RowMatrix m(models, bins);
    for (int i = 0; i < models; i += 4) {
      const Eigen::VectorXf base = test::random_histogram(rng, bins);
      for (int k = 0; k < 4; ++k) m.row(i + k) = perturbed(base).transpose();
    }
    // Thresholds around the distance a perturbation moves a model.
    float typical = 0;
    for (int i = 0; i < 20; ++i)
      typical += metric->distance(m.row(i).transpose(), perturbed(m.row(i).transpose())) / 20;
    std::vector<float> thresholds(models);
    for (auto& t : thresholds) t = typical * (0.3f + 2.5f * u(rng));
    // Many models at the largest threshold, the kd-tree's search radius: a tree that searched a
    // smaller radius would lose some of their answers.
    for (int i = 0; i < models; i += 3) thresholds[static_cast<std::size_t>(i)] = typical * 2.8f;
    thresholds[7] = 0.0f;  // a model that admits only itself

    BoundedSearch tree(m, thresholds, metric, name, SearchMode::KdTree);
    BoundedSearch scan(m, thresholds, metric, name, SearchMode::Scan);
    REQUIRE(tree.uses_kdtree());
    REQUIRE_FALSE(scan.uses_kdtree());
    std::size_t hits = 0, empty = 0, several = 0;
    for (int q = 0; q < 300; ++q) {
      Eigen::VectorXf query;
      if (q % 3 == 2) {
        query = test::random_histogram(rng, bins);  // somewhere new
      } else {
        // A model moved by a random amount: distances spread over every threshold.
        query = perturbed(m.row(static_cast<Eigen::Index>(rng() % models)).transpose(), 4.0f * u(rng));
      }
      const auto a = tree.admitted(query), b = scan.admitted_by_scan(query);
      REQUIRE(a == b);
      hits += a.size();
      empty += a.empty();
      several += a.size() > 1;
    }
    // Both kinds of answer occurred, so the comparison meant something.
    CHECK(hits > 50);
    CHECK(empty > 20);
    CHECK(several > 5);
    // A model always admits itself, even with threshold 0.
    CHECK(tree.admitted(m.row(7).transpose()) == scan.admitted_by_scan(m.row(7).transpose()));
    const auto self = tree.admitted(m.row(7).transpose());
    CHECK(std::find(self.begin(), self.end(), 7) != self.end());
  }
}

TEST_CASE("metrics FLANN cannot search fall back to the exact scan") {
  auto emd = plugin_metric("emd");
  emd->set_layout({4, 4});
  std::mt19937 rng(3);
  RowMatrix m(20, 16);
  for (int i = 0; i < 20; ++i) m.row(i) = test::random_histogram(rng, 16).transpose();
  BoundedSearch s(m, std::vector<float>(20, 0.1f), emd, "emd", SearchMode::KdTree);
  CHECK_FALSE(s.uses_kdtree());
  CHECK(s.admitted(m.row(3).transpose()) == s.admitted_by_scan(m.row(3).transpose()));

  // A metric from another plugin (here: the test's own) is searched by scan too.
  auto own = std::make_shared<test::TestL2>();
  BoundedSearch t(m, std::vector<float>(20, 0.05f), own, "test_l2", SearchMode::KdTree);
  CHECK_FALSE(t.uses_kdtree());
  const auto hit = t.admitted(m.row(5).transpose());
  CHECK(std::find(hit.begin(), hit.end(), 5) != hit.end());
}

TEST_CASE("no models: nothing is admitted") {
  auto own = std::make_shared<test::TestL2>();
  BoundedSearch s(RowMatrix(0, 4), {}, own, "l2", SearchMode::KdTree);
  CHECK(s.admitted(test::vec({0.25f, 0.25f, 0.25f, 0.25f})).empty());
}
