// Algorithms 3 and 4 (thesis §6.3.2) on hand-made examples.
#include "classifier_fixtures.h"
#include "classifier_internals.h"

using namespace homesight;
using namespace homesight::classifiers;
using homesight::test::TestL2;
using homesight::test::vec;

namespace {

RowMatrix rows(std::initializer_list<Eigen::VectorXf> r) {
  RowMatrix m(static_cast<Eigen::Index>(r.size()), r.begin()->size());
  Eigen::Index i = 0;
  for (const auto& v : r) m.row(i++) = v.transpose();
  return m;
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Figure 6-2: five views A–E of one object from three viewing angles. C, D and E share an angle
// and are 8 cm apart in distance (C–D, D–E physical neighbours; C–E 16 cm apart, not); A and B
// are alone at their angles. B, seen from another angle, still falls in D's neighbourhood.
enum { A, B, C, D, E };
const std::vector<ExampleFacts> kFigure62Facts = {{0, 2.00}, {1, 1.50}, {2, 1.00}, {2, 1.08}, {2, 1.16}};
RowMatrix figure62_features() {
  return rows({vec({2.0f, 2.0f}), vec({0.3f, 0.25f}), vec({0.0f, 0.0f}), vec({0.3f, 0.0f}), vec({0.5f, 0.0f})});
}

}  // namespace

TEST_CASE("figure 6-2: neighbourhoods from physical neighbours (Algorithm 3, eq. 6.2-6.3)") {
  TestL2 l2;
  const RowMatrix d = pairwise_distances(figure62_features(), l2);
  const Neighbourhoods nb = neighbourhoods(d, kFigure62Facts, 0.10);
  CHECK(nb.neighbours[C] == std::vector<int>{D});
  CHECK(nb.neighbours[D] == std::vector<int>{B, C, E});
  CHECK(nb.neighbours[E] == std::vector<int>{D});
  // A and B have no physical neighbour: threshold 0, nothing in their neighbourhood.
  CHECK(nb.neighbours[A].empty());
  CHECK(nb.neighbours[B].empty());
  CHECK(nb.threshold[A] == 0.0f);
  // eq. 6.2: the largest feature distance to a physical neighbour.
  CHECK(nb.threshold[C] == doctest::Approx(0.3));
  CHECK(nb.threshold[D] == doctest::Approx(0.3));
  CHECK(nb.threshold[E] == doctest::Approx(0.2));

  // Widening the physical threshold to 0.2 m makes C and E physical neighbours too.
  const Neighbourhoods wide = neighbourhoods(d, kFigure62Facts, 0.20);
  CHECK(wide.threshold[C] == doctest::Approx(0.5));
  CHECK(sorted(wide.neighbours[C]) == std::vector<int>{B, D, E});

  // Algorithm 4 keeps D alone: it covers B, C and E; A is left (it would cover nobody).
  const ObjectSelection sel = select_models(figure62_features(), kFigure62Facts, l2, 0.10);
  CHECK(sel.models == std::vector<int>{D});
  CHECK(sel.covered == std::vector<int>{3});
  CHECK(sel.thresholds[0] == doctest::Approx(0.3));
}

TEST_CASE("Algorithm 4: greedy cover, ties by the smallest neighbourhood variance") {
  Neighbourhoods nb;
  nb.neighbours = {{1, 2, 3}, {0, 2}, {0, 1, 3, 4}, {4, 5, 6}, {3, 5, 6, 7}, {4}, {}, {}};
  nb.variance = {0.3f, 0.2f, 0.5f, 0.1f, 0.1f, 0.0f, 0.0f, 0.0f};
  nb.threshold.assign(8, 1.0f);
  // 2 and 4 both cover four: 4 has the smaller variance. Then 0, 1 and 2 each cover two of what
  // is left: 1 has the smallest variance, and covers the rest.
  CHECK(greedy_cover(nb) == std::vector<int>{4, 1});

  SUBCASE("stops when the best pick would cover one example") {
    Neighbourhoods s;
    s.neighbours = {{1, 2}, {0}, {0}, {4}, {3}, {}};
    s.variance.assign(6, 0.0f);
    s.threshold.assign(6, 1.0f);
    CHECK(greedy_cover(s) == std::vector<int>{0});  // 3 would cover only 4
  }
  SUBCASE("an object always keeps one model") {
    Neighbourhoods s;
    s.neighbours = {{}, {}, {}};
    s.variance = {0.0f, 0.0f, 0.0f};
    s.threshold.assign(3, 0.0f);
    CHECK(greedy_cover(s) == std::vector<int>{0});
    s.neighbours = {{1}, {0}, {}};
    CHECK(greedy_cover(s) == std::vector<int>{0});
  }
  SUBCASE("earliest example breaks a full tie") {
    Neighbourhoods s;
    s.neighbours = {{1, 2}, {0, 2}, {0, 1}};
    s.variance.assign(3, 0.25f);
    s.threshold.assign(3, 1.0f);
    CHECK(greedy_cover(s) == std::vector<int>{0});
  }
}

TEST_CASE("model selection end to end: one model per run of similar views") {
  // One object at two angles; at each, five views 6 cm apart (only adjacent ones are physical
  // neighbours), whose features step by 0.25 (exact in float). Every threshold is 0.25, every
  // neighbourhood is the adjacent views. Algorithm 4 keeps the first view covering two at each
  // angle (views 1 and 6), then stops: what is left would cover one view each.
  std::vector<ExampleFacts> facts;
  RowMatrix h(10, 1);
  for (int i = 0; i < 10; ++i) {
    facts.push_back({i / 5, 1.0 + 0.06 * (i % 5)});
    h(i, 0) = (i < 5 ? 0.0f : 10.0f) + 0.25f * static_cast<float>(i % 5);
  }
  TestL2 l2;
  const ObjectSelection sel = select_models(h, facts, l2, 0.10);
  CHECK(sel.models == std::vector<int>{1, 6});
  CHECK(sel.thresholds == std::vector<float>{0.25f, 0.25f});
  CHECK(sel.covered == std::vector<int>{2, 2});
  CHECK(sel.examples == 10);
}

TEST_CASE("views of unknown distance have no physical neighbours") {
  std::vector<ExampleFacts> facts = {{0, std::nan("")}, {0, 1.0}, {0, 1.05}};
  const RowMatrix h = rows({vec({0.0f}), vec({1.0f}), vec({2.0f})});
  TestL2 l2;
  const Neighbourhoods nb = neighbourhoods(pairwise_distances(h, l2), facts, 0.10);
  CHECK(nb.threshold[0] == 0.0f);
  CHECK(nb.threshold[1] == doctest::Approx(1.0));
  CHECK(nb.neighbours[1] == std::vector<int>{0, 2});
}

TEST_CASE("a part of a view is a physical neighbour only of parts cut alike") {
  // Two whole views 5 cm apart, a part of each cut alike (variant 101), one cut otherwise (202).
  std::vector<ExampleFacts> facts = {{0, 1.0, 0}, {0, 1.05, 0}, {0, 1.0, 101}, {0, 1.05, 101}, {0, 1.0, 202}};
  const RowMatrix h = rows({vec({0.0f}), vec({0.1f}), vec({3.0f}), vec({3.2f}), vec({9.0f})});
  TestL2 l2;
  const Neighbourhoods nb = neighbourhoods(pairwise_distances(h, l2), facts, 0.10);
  // A whole view's threshold is not widened by the far-away parts.
  CHECK(nb.threshold[0] == doctest::Approx(0.1));
  CHECK(nb.threshold[2] == doctest::Approx(0.2));
  CHECK(nb.threshold[4] == 0.0f);
}
