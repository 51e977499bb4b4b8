// Histogram spreading (thesis §2.4.2): the components and their use by a feature.
#include <limits>
#include <random>

#include "feature_fixtures.h"
#include "homesight/components/spreading.h"

using namespace homesight;
using namespace homesight::test;

namespace {
std::shared_ptr<HistogramSpreading> scheme(const std::string& name) {
  auto c = std::dynamic_pointer_cast<HistogramSpreading>(plugin_registry().create_component("spreading", name));
  REQUIRE(c);
  return c;
}
Eigen::VectorXf spread(const std::string& name, const BinGrid& grid, HistogramSpreading::Positions pos,
                       Eigen::VectorXf weights = Eigen::VectorXf()) {
  long long size = 1;
  for (int n : grid.layout) size *= n;
  Eigen::VectorXf bins = Eigen::VectorXf::Zero(size);
  scheme(name)->accumulate(grid, pos, weights, bins);
  return bins;
}
}  // namespace

TEST_CASE("both spreading schemes are registered") {
  const auto names = plugin_registry().component_names("spreading");
  CHECK(std::find(names.begin(), names.end(), "none") != names.end());
  CHECK(std::find(names.begin(), names.end(), "linear") != names.end());
}

TEST_CASE("the §2.4.2 example: 1.25 in [0, 3) with width-1 bins adds 0.75, 1, 0.25") {
  HistogramSpreading::Positions pos(1, 1);
  pos << 1.25f;
  const Eigen::VectorXf bins = spread("linear", BinGrid{{3}, {}}, pos);
  CHECK(bins[0] == doctest::Approx(0.75));
  CHECK(bins[1] == doctest::Approx(1.0));
  CHECK(bins[2] == doctest::Approx(0.25));
  const Eigen::VectorXf plain = spread("none", BinGrid{{3}, {}}, pos);
  CHECK(plain[0] == 0.0f);
  CHECK(plain[1] == 1.0f);
  CHECK(plain[2] == 0.0f);
}

TEST_CASE("4-D samples, binned four coordinates at once, fall where the per-coordinate loop puts them") {
  // The same samples on a 5-D grid with a one-bin last dimension take the general loop (one
  // coordinate at a time) and index the same bins; out-of-range, NaN and infinite coordinates
  // among them.
  std::mt19937 gen(5);
  std::uniform_real_distribution<float> u(-1.0f, 7.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const int rows = 3000;
  HistogramSpreading::Positions four(rows, 4), five(rows, 5);
  Eigen::VectorXf weights(rows);
  for (int i = 0; i < rows; ++i) {
    for (int d = 0; d < 4; ++d) four(i, d) = u(gen);
    if (i % 17 == 0) four(i, i % 4) = nan;
    if (i % 23 == 0) four(i, (i + 1) % 4) = i % 2 ? inf : -inf;
    if (i % 29 == 0) four(i, (i + 2) % 4) = 6.0f;  // the upper end of the range
    five.row(i) << four.row(i), 0.5f;
    weights[i] = 0.25f + static_cast<float>(i % 5);
  }
  const BinGrid grid4{{6, 5, 5, 6}, {true, false, false, false}}, grid5{{6, 5, 5, 6, 1}, {}};
  const Eigen::VectorXf a = spread("none", grid4, four), b = spread("none", grid5, five);
  CHECK(a == b);
  CHECK(a.sum() > 0.5f * rows);
  CHECK(spread("none", grid4, four, weights) == spread("none", grid5, five, weights));
}

TEST_CASE("linear spreading adds 2^dim per sample, edges and circular dimensions included") {
  HistogramSpreading::Positions pos(4, 2);
  pos << 1.25f, 2.5f,  // interior
      0.1f, 0.9f,      // at the low edges
      3.0f, 4.0f,      // the upper ends count in the last bins
      0.5f, 3.75f;
  const Eigen::VectorXf bins = spread("linear", BinGrid{{3, 4}, {}}, pos);
  CHECK(bins.sum() == doctest::Approx(4.0 * 4));
  // A circular dimension wraps: 0.25 in 4 bins sends 0.75 to the last bin.
  HistogramSpreading::Positions one(1, 1);
  one << 0.25f;
  const Eigen::VectorXf wrapped = spread("linear", BinGrid{{4}, {true}}, one);
  CHECK(wrapped[3] == doctest::Approx(0.75));
  CHECK(wrapped[0] == doctest::Approx(1.0));
  CHECK(wrapped[1] == doctest::Approx(0.25));
  // A non-circular one keeps the share in the edge bin.
  const Eigen::VectorXf clamped = spread("linear", BinGrid{{4}, {}}, one);
  CHECK(clamped[0] == doctest::Approx(1.75));
  CHECK(clamped[1] == doctest::Approx(0.25));
  CHECK(clamped[3] == 0.0f);
}

TEST_CASE("2-D linear spreading is the product of the per-dimension shares") {
  HistogramSpreading::Positions pos(1, 2);
  pos << 1.25f, 1.5f;  // dimension 0: 0.75 / 1 / 0.25; dimension 1: 0.5 / 1 / 0.5
  const Eigen::VectorXf b = spread("linear", BinGrid{{3, 3}, {}}, pos);
  CHECK(b[0 * 3 + 0] == doctest::Approx(0.375));
  CHECK(b[1 * 3 + 1] == doctest::Approx(1.0));
  CHECK(b[2 * 3 + 2] == doctest::Approx(0.125));
  CHECK(b[1 * 3 + 0] == doctest::Approx(0.5));
  CHECK(b.sum() == doctest::Approx(4.0));
}

TEST_CASE("weights scale each sample's contribution") {
  HistogramSpreading::Positions pos(2, 1);
  pos << 0.5f, 1.5f;
  Eigen::VectorXf w(2);
  w << 2.0f, 0.5f;
  const Eigen::VectorXf b = spread("none", BinGrid{{2}, {}}, pos, w);
  CHECK(b[0] == 2.0f);
  CHECK(b[1] == 0.5f);
}

TEST_CASE("inconsistent calls are refused") {
  HistogramSpreading::Positions pos(1, 2);
  pos << 0.5f, 0.5f;
  Eigen::VectorXf bins = Eigen::VectorXf::Zero(3);
  CHECK_THROWS_AS(scheme("none")->accumulate(BinGrid{{3}, {}}, pos, Eigen::VectorXf(), bins), Error);
  CHECK_THROWS_AS(scheme("linear")->accumulate(BinGrid{{2, 2}, {}}, pos, Eigen::VectorXf(), bins), Error);
}

TEST_CASE("a feature spreads with `spreading: linear`: the §2.4.2 example through the hue histogram") {
  // (150, 200, 0) has hue 1.25 and saturation 1; with 6 bins one bin is one hue unit.
  const Frame f = make_frame({{0, 0, 1, 150, 200, 0}});
  const auto h = run_feature("features.hue_saturation", "bins: 6\nspreading: linear", f, whole(f));
  REQUIRE(h.size() == 1);
  CHECK(h[0].bins[0] == doctest::Approx(0.375));
  CHECK(h[0].bins[1] == doctest::Approx(0.5));
  CHECK(h[0].bins[2] == doctest::Approx(0.125));
  const auto plain = run_feature("features.hue_saturation", "bins: 6", f, whole(f));
  CHECK(plain[0].bins[1] == doctest::Approx(1.0));
}

TEST_CASE("an unknown spreading scheme is a config error that suggests the right name") {
  try {
    NodeHarness h(plugin_registry(), "features.sprh", "spreading: lineer");
    FAIL("accepted an unknown spreading scheme");
  } catch (const ConfigErrors& e) {
    CHECK(std::string(e.what()).find("did you mean 'linear'") != std::string::npos);
  }
}
