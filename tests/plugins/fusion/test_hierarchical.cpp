// fusion.hierarchical (thesis §7.5): features in a tree by invariance, majority across branches.
#include "fusion_fixtures.h"

using namespace homesight;
using namespace homesight::fusiontest;

namespace {
const std::vector<std::string> kLabels = {"red sofa", "red chair", "blue sofa"};
const char* kTree =
    "features: [transformed_rgb, opponent_color, sprh]\n"
    "tree:\n"
    "  - {name: colour, rule: confirm, children: [transformed_rgb, opponent_color]}\n"
    "  - {name: shape, children: [sprh]}\n";

// The case of the issue: a red sofa. Colour cannot tell the red sofa from the red chair
// (transformed RGB admits both), opponent colour leans to the chair under warm light; the shape
// feature admits both sofas. Two colour features agree on "red chair" against shape.
void feed(NodeHarness& h) {
  h.input("scores", Value::make(ScoresList{scores(kLabels, {1, 1, 0})}));  // transformed_rgb
  h.input("scores", Value::make(ScoresList{scores(kLabels, {0, 1, 0})}));  // opponent_color
  h.input("scores", Value::make(ScoresList{scores(kLabels, {1, 0, 1})}));  // sprh
}
}  // namespace

TEST_CASE("plain majority is fooled by two colour features agreeing against shape; the tree is not") {
  NodeHarness plain(test::plugin_registry(), "fusion.majority");
  feed(plain);
  const Scores p = plain.process().get<ScoresList>("scores").at(0);
  // red chair has 2 of 3 votes (both colour features), as many as red sofa: a tie at best.
  const std::vector<std::string> plain_best = p.best();
  CHECK(plain_best.size() == 2);
  CHECK(std::find(plain_best.begin(), plain_best.end(), "red chair") != plain_best.end());

  NodeHarness tree(test::plugin_registry(), "fusion.hierarchical", kTree);
  feed(tree);
  const Scores t = tree.process().get<ScoresList>("scores").at(0);
  CHECK(t.best() == std::vector<std::string>{"red sofa"});
  // colour branch: red sofa 1·(1+0)/2 = 0.5, red chair 1·(1+1)/2 = 1; shape: sofas 1.
  // Root majority of two branches: only red sofa is in both; support (0.5 + 1) / 2.
  CHECK(fusiontest::values(t) == std::vector<float>{0.75f, 0.0f, 0.0f});
  const Json r = tree.node().report();
  CHECK(r["tree"] == "majority(confirm(transformed_rgb, opponent_color), majority(sprh))");
  CHECK(r["decided"] == 1);
}

TEST_CASE("a confirming feature never adds a label, it only strengthens one") {
  NodeHarness h(test::plugin_registry(), "fusion.hierarchical",
                "features: [transformed_rgb, opponent_color]\ntree: [{rule: confirm, children: [transformed_rgb, "
                "opponent_color]}]");
  h.input("scores", Value::make(ScoresList{scores(kLabels, {1, 1, 0})}));
  h.input("scores", Value::make(ScoresList{scores(kLabels, {0, 1, 1})}));
  const Scores t = h.process().get<ScoresList>("scores").at(0);
  CHECK(fusiontest::values(t) == std::vector<float>{0.5f, 1.0f, 0.0f});
  CHECK(t.best() == std::vector<std::string>{"red chair"});
}

TEST_CASE("no tree: every feature is its own branch, i.e. plain majority") {
  NodeHarness h(test::plugin_registry(), "fusion.hierarchical", "features: [a, b, c]");
  feed(h);
  const Scores t = h.process().get<ScoresList>("scores").at(0);
  CHECK(t.best().size() == 2);  // red sofa and red chair, as fusion.majority
}

TEST_CASE("tree errors name the node and the parameter") {
  auto fails = [](const std::string& yaml, const std::string& what) {
    try {
      NodeHarness h(test::plugin_registry(), "fusion.hierarchical", yaml);
      FAIL("no error for: " << yaml);
    } catch (const Error& e) {
      CHECK(e.category() == ErrorCategory::Config);
      CHECK(e.node() == "fusion.hierarchical");
      CHECK_MESSAGE(std::string(e.what()).find(what) != std::string::npos, e.what());
    }
  };
  fails("features: [transformed_rgb, sprh]\ntree: [transformed_rbg, sprh]", "did you mean 'transformed_rgb'?");
  fails("features: [transformed_rgb, sprh]\ntree: [sprh, {children: [sprh]}]", "used twice");
  fails("features: [a, b]\ntree: [{rule: vote, children: [a, b]}]", "rule must be majority or confirm");
  fails("features: [a, b]\ntree: [{rule: confirm, children: [a]}, b]", "confirm branch needs");
  fails("features: [a, b]\ntree: [{name: x, childs: [a, b]}]", "unknown key 'childs'");
  fails("features: []", "parameter 'features'");
}

TEST_CASE("more inputs wired than features named: an error naming 'features'") {
  NodeHarness h(test::plugin_registry(), "fusion.hierarchical", "features: [a, b]");
  feed(h);
  try {
    h.process();
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.param() == "features");
    CHECK(std::string(e.what()).find("3 scores inputs") != std::string::npos);
  }
}
