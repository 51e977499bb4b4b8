// The colour histograms: features.opponent_color, features.transformed_rgb, features.hue_saturation.
#include <random>

#include "feature_fixtures.h"

using namespace homesight;
using namespace homesight::test;

namespace {
std::vector<ColouredPoint> random_colours(int n, int lo, int hi, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> c(lo, hi);
  std::vector<ColouredPoint> pts;
  for (int i = 0; i < n; ++i) pts.push_back({0.01f * static_cast<float>(i), 0.0f, 1.0f, c(gen), c(gen), c(gen)});
  return pts;
}
}  // namespace

TEST_CASE("opponent colour: hand-computed bins") {
  // (200, 100, 50): RG = 100, YB = 200 → with 8 bins of 64 over [−256, 256): bins 5 and 7.
  // (0, 0, 255): RG = 0 → bin 4; YB = −510, clipped to −256 → bin 0.
  const Frame f = make_frame({{0, 0, 1, 200, 100, 50}, {0, 0, 1, 0, 0, 255}});
  const auto h = run_feature("features.opponent_color", "bins: 8", f, whole(f));
  REQUIRE(h.size() == 1);
  CHECK(h[0].feature == "opponent_color");
  CHECK(h[0].layout == std::vector<int>{8, 8});
  CHECK(h[0].bins[5 * 8 + 7] == doctest::Approx(0.5));
  CHECK(h[0].bins[4 * 8 + 0] == doctest::Approx(0.5));
  check_normalised(h[0]);
}

TEST_CASE("opponent colour: unchanged under an intensity offset") {
  auto pts = random_colours(500, 0, 200, 1);
  const Frame f = make_frame(pts);
  for (auto& p : pts) p.r += 40, p.g += 40, p.b += 40;
  const Frame g = make_frame(pts);
  for (const char* params : {"bins: 16", "bins: 8\nspreading: linear"}) {
    const auto a = run_feature("features.opponent_color", params, f, whole(f));
    const auto b = run_feature("features.opponent_color", params, g, whole(g));
    CHECK(l1_difference(a[0], b[0]) == 0.0);
  }
}

TEST_CASE("transformed RGB: hand-computed bins") {
  // R = 0, 0, 10, 10 → z = −1, −1, 1, 1; G constant (σ = 0 → z = 0); B = 0, 30, 0, 30 → z = ±1.
  // With 6 bins over [−3, 3] (width 1): z = −1 → bin 2, 0 → bin 3, 1 → bin 4.
  const Frame f = make_frame({{0, 0, 1, 0, 50, 0}, {0, 0, 1, 0, 50, 30}, {0, 0, 1, 10, 50, 0}, {0, 0, 1, 10, 50, 30}});
  const auto h = run_feature("features.transformed_rgb", "bins: 6", f, whole(f));
  CHECK(h[0].feature == "transformed_rgb");
  CHECK(h[0].layout == std::vector<int>{3, 6});
  Eigen::VectorXf want = Eigen::VectorXf::Zero(18);
  want[2] = want[4] = 1.0f / 6;            // R
  want[6 + 3] = 1.0f / 3;                  // G
  want[12 + 2] = want[12 + 4] = 1.0f / 6;  // B
  CHECK((h[0].bins - want).cwiseAbs().maxCoeff() < 1e-6f);
}

TEST_CASE("transformed RGB: unchanged under per-channel colour scaling and offset") {
  auto pts = random_colours(800, 0, 80, 2);
  const Frame f = make_frame(pts);
  for (auto& p : pts) p.r = 2 * p.r + 10, p.g = 3 * p.g + 5, p.b = p.b + 100;
  const Frame g = make_frame(pts);
  for (const char* params : {"bins: 16", "bins: 32\nspreading: linear"}) {
    const auto a = run_feature("features.transformed_rgb", params, f, whole(f));
    const auto b = run_feature("features.transformed_rgb", params, g, whole(g));
    check_normalised(a[0]);
    CHECK(l1_difference(a[0], b[0]) < 1e-5);
  }
}

TEST_CASE("hue-saturation: hand-computed bins") {
  // Red: hue 0, S 1 → bin 0. Green: hue 2 → 2·16/6 = 5.3 → bin 5, S 1. Grey: no hue, adds nothing.
  // (200, 100, 100): hue 0, S = 0.5 → bin 0. Total 2.5: bin 0 = 0.6, bin 5 = 0.4.
  const Frame f =
      make_frame({{0, 0, 1, 255, 0, 0}, {0, 0, 1, 0, 255, 0}, {0, 0, 1, 100, 100, 100}, {0, 0, 1, 200, 100, 100}});
  const auto h = run_feature("features.hue_saturation", "", f, whole(f));
  CHECK(h[0].feature == "hue_saturation");
  CHECK(h[0].layout == std::vector<int>{16});
  CHECK(h[0].bins[0] == doctest::Approx(0.6));
  CHECK(h[0].bins[5] == doctest::Approx(0.4));
  // Blue (hue 4 → bin 10) and magenta (hue 5 → bin 13).
  const Frame g = make_frame({{0, 0, 1, 0, 0, 255}, {0, 0, 1, 255, 0, 255}});
  const auto k = run_feature("features.hue_saturation", "", g, whole(g));
  CHECK(k[0].bins[10] == doctest::Approx(0.5));
  CHECK(k[0].bins[13] == doctest::Approx(0.5));
}

TEST_CASE("hue-saturation: unchanged under intensity scaling") {
  auto pts = random_colours(600, 0, 127, 3);
  for (auto& p : pts) p.r *= 2, p.g *= 2, p.b *= 2;  // even, so halving is exact
  const Frame f = make_frame(pts);
  for (auto& p : pts) p.r /= 2, p.g /= 2, p.b /= 2;
  const Frame g = make_frame(pts);
  for (const char* params : {"", "spreading: linear"}) {
    const auto a = run_feature("features.hue_saturation", params, f, whole(f));
    const auto b = run_feature("features.hue_saturation", params, g, whole(g));
    check_normalised(a[0]);
    CHECK(l1_difference(a[0], b[0]) == 0.0);
  }
}

TEST_CASE("colour features: an empty or all-grey segment gives the uniform histogram") {
  const Frame f = make_frame({{0, 0, 1, 90, 90, 90}});
  Segments segs = whole(f);
  segs.push_back(Segment{});
  for (const char* type : {"features.opponent_color", "features.transformed_rgb", "features.hue_saturation"}) {
    const auto h = run_feature(type, "", f, segs);
    REQUIRE(h.size() == 2);
    check_normalised(h[0]);
    check_normalised(h[1]);
    CHECK(h[1].bins.maxCoeff() == doctest::Approx(h[1].bins.minCoeff()));
  }
  const auto grey = run_feature("features.hue_saturation", "", f, whole(f));
  CHECK(grey[0].bins.maxCoeff() == doctest::Approx(1.0 / 16));
}
