// fusion.majority (thesis §6.3.3, figure 6-4): strict majority of the per-feature 0/1 votes.
#include "fusion_fixtures.h"
#include "algorithms/multimodal.h"

using namespace homesight;
using namespace homesight::fusiontest;

namespace {
const std::vector<std::string> kLabels = {"red sofa", "red chair", "cardboard box", "yellow ball"};
NodeHarness make(const std::string& params = "") {
  return NodeHarness(test::plugin_registry(), "fusion.majority", params);
}
}  // namespace

TEST_CASE("figure 6-4: three features' 0/1 vectors fuse to the labels most of them admit") {
  // Three features (sprh, transformed RGB, opponent colour) each admit some labels; only the
  // first is admitted by more than half of them.
  const Scores sprh = scores(kLabels, {1, 1, 0, 0});
  const Scores trgb = scores(kLabels, {1, 0, 1, 0});
  const Scores opp = scores(kLabels, {1, 0, 0, 1});
  NodeHarness h = make();
  h.input("scores", Value::make(ScoresList{sprh})).input("scores", Value::make(ScoresList{trgb}));
  h.input("scores", Value::make(ScoresList{opp}));
  const PortValues out = h.process();
  const ScoresList& fused = out.get<ScoresList>("scores");
  REQUIRE(fused.size() == 1);
  CHECK(fused[0].labels == kLabels);
  CHECK(values(fused[0]) == std::vector<float>{1, 0, 0, 0});
  CHECK(fused[0].best() == std::vector<std::string>{"red sofa"});
  CHECK(fused[0].confidence == doctest::Approx(1.0));  // all three voted for it
}

TEST_CASE("ties (several labels kept) and unknowns (none) are reported") {
  NodeHarness h = make();
  // Segment 0: two of three vote for sofa and chair -> tie. Segment 1: every label once -> unknown.
  // Segment 2: two of three for the box -> decided.
  h.input("scores", Value::make(ScoresList{scores(kLabels, {1, 1, 0, 0}), scores(kLabels, {1, 0, 0, 0}),
                                           scores(kLabels, {0, 0, 1, 0})}));
  h.input("scores", Value::make(ScoresList{scores(kLabels, {1, 1, 0, 0}), scores(kLabels, {0, 1, 0, 0}),
                                           scores(kLabels, {0, 0, 1, 0})}));
  h.input("scores", Value::make(ScoresList{scores(kLabels, {0, 0, 0, 0}), scores(kLabels, {0, 0, 1, 0}),
                                           scores(kLabels, {0, 0, 0, 0})}));
  const ScoresList fused = h.process().get<ScoresList>("scores");
  REQUIRE(fused.size() == 3);
  CHECK(fused[0].best().size() == 2);
  CHECK(fused[1].best().empty());
  CHECK(fused[1].confidence == 0.0f);
  CHECK(fused[2].best() == std::vector<std::string>{"cardboard box"});
  CHECK(fused[2].confidence == doctest::Approx(2.0 / 3.0));
  const Json r = h.node().report();
  CHECK(r["segments"] == 3);
  CHECK(r["ties"] == 1);
  CHECK(r["unknown"] == 1);
  CHECK(r["decided"] == 1);
}

TEST_CASE("strict majority: half of an even number of votes is not enough") {
  const Scores a = scores({"x", "y"}, {1, 0}), b = scores({"x", "y"}, {0, 1});
  const Scores two = fusion::majority_vote({&a, &b}, 0.5f);
  CHECK(values(two) == std::vector<float>{0, 0});
  const Scores c = scores({"x", "y"}, {1, 1});
  const Scores three = fusion::majority_vote({&a, &b, &c}, 0.5f);
  CHECK(values(three) == std::vector<float>{1, 1});
}

TEST_CASE("different label sets are united in first-appearance order") {
  const Scores a = scores({"b", "a"}, {1, 0}), b = scores({"a", "c"}, {0, 1}), c = scores({"c", "b"}, {1, 1});
  const Scores f = fusion::majority_vote({&a, &b, &c}, 0.5f);
  CHECK(f.labels == std::vector<std::string>{"b", "a", "c"});
  CHECK(values(f) == std::vector<float>{1, 0, 1});
}

TEST_CASE("vote_threshold decides what a real-valued score votes for") {
  const Scores a = scores({"x", "y"}, {0.7f, 0.3f}), b = scores({"x", "y"}, {0.4f, 0.6f}),
               c = scores({"x", "y"}, {0.45f, 0.55f});
  CHECK(values(fusion::majority_vote({&a, &b, &c}, 0.5f)) == std::vector<float>{0, 1});
  CHECK(values(fusion::majority_vote({&a, &b, &c}, 0.4f)) == std::vector<float>{1, 1});
}

TEST_CASE("vote: best — each input votes for its top label only (graded answers, knn scoring: margin)") {
  // Margins: x is admitted by all three, but is the best answer of only one; y is the best of two.
  const Scores a = scores({"x", "y"}, {0.9f, 0.2f}), b = scores({"x", "y"}, {0.1f, 0.3f}),
               c = scores({"x", "y"}, {0.2f, 0.6f});
  CHECK(values(fusion::majority_vote({&a, &b, &c}, 0.0f)) == std::vector<float>{1, 1});  // thresholds: a tie
  CHECK(values(fusion::majority_vote({&a, &b, &c}, 0.5f, true)) == std::vector<float>{0, 1});
  // An all-zero input (unknown) votes for nothing; equal top scores vote for both.
  const Scores none = scores({"x", "y"}, {0, 0}), both = scores({"x", "y"}, {0.5f, 0.5f});
  CHECK(values(fusion::majority_vote({&none, &both, &a}, 0.5f, true)) == std::vector<float>{1, 0});
  NodeHarness h = make("vote: best");
  h.input("scores", Value::make(ScoresList{a}))
      .input("scores", Value::make(ScoresList{b}))
      .input("scores", Value::make(ScoresList{c}));
  CHECK(h.process().get<ScoresList>("scores")[0].best() == std::vector<std::string>{"y"});
}

TEST_CASE("inputs of different segment counts: a data error naming the node and port") {
  NodeHarness h = make();
  h.input("scores", Value::make(ScoresList{scores(kLabels, {1, 0, 0, 0})}));
  h.input("scores", Value::make(ScoresList{}));
  try {
    h.process();
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.node() == "fusion.majority");
    CHECK(e.port() == "scores");
    CHECK(std::string(e.what()).find("(1, 0)") != std::string::npos);
  }
}

TEST_CASE("a bad vote_threshold is refused before anything runs") {
  CHECK_THROWS_WITH_AS(make("vote_threshold: 2"), doctest::Contains("vote_threshold"), ConfigErrors);
}
