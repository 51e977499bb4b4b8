// features.sprh (thesis §3.3.7, §5.3.4).
#include "feature_fixtures.h"

using namespace homesight;
using namespace homesight::test;

namespace {
// Two oriented points: every sampled pair is the same pair, in one order or the other.
void two_surflets(Eigen::Vector3f n1, Eigen::Vector3f n2, Frame& f, Normals& n) {
  Eigen::Matrix3Xf p(3, 2), nn(3, 2);
  p.col(0) = Eigen::Vector3f(0, 0, 0), p.col(1) = Eigen::Vector3f(1, 0, 0);
  nn.col(0) = n1, nn.col(1) = n2;
  f = frame_of(p);
  n = make_normals(nn);
}
}  // namespace

TEST_CASE("defaults: 5 angle bins, 5 distance bins, 625 bins, layout {α, φ, θ, d}") {
  Eigen::Matrix3Xf p, n;
  ellipsoid(500, {0.1f, 0.05f, 0.08f}, {0, 0, 1}, p, n);
  const Frame f = frame_of(p);
  const Normals normals = make_normals(n);
  const auto h = run_feature("features.sprh", "", f, whole(f), &normals);
  REQUIRE(h.size() == 1);
  CHECK(h[0].feature == "sprh");
  CHECK(h[0].layout == std::vector<int>{5, 5, 5, 5});
  check_normalised(h[0]);
}

TEST_CASE("hand-computed: perpendicular normals give α = 0, cos φ = 0, cos θ = −1, d = size") {
  // n1 = z, n2 = y, p2 − p1 = x: u = z, v = x × z = −y, w = u × v = x; α = atan2(0, 0) = 0,
  // cos φ = 0, cos θ = v·n2 = −1, d/size = 1. With 5 bins: α → 2.5 (bin 2), cos φ → bin 2,
  // cos θ → bin 0, d → bin 4: index ((2·5 + 2)·5 + 0)·5 + 4 = 304. The other order gives the same.
  Frame f;
  Normals n;
  two_surflets({0, 0, 1}, {0, 1, 0}, f, n);
  const auto h = run_feature("features.sprh", "pairs: 50", f, whole(f), &n);
  CHECK(h[0].bins[304] == doctest::Approx(1.0));
}

TEST_CASE("hand-computed: the reference surflet is the one whose normal is closer to the line (eq. 3.1)") {
  // n1 = z is perpendicular to the line, n2 = (x + z)/√2 at 45°: point 2 is the reference, so
  // u = n2, p_t − p_s = −x, cos φ = −1/√2, v = (−x) × u / |…| = y, w = u × v = (−x + z)/√2,
  // α = atan2(w·n1, u·n1) = atan2(1/√2, 1/√2) = π/4, cos θ = v·n1 = 0. With A = 4, D = 2:
  // α → (π/4 + π)/(2π)·4 = 2.5 (bin 2), cos φ → (1 − 1/√2)·2 = 0.59 (bin 0), cos θ → 2 (bin 2),
  // d → bin 1: index ((2·4 + 0)·4 + 2)·2 + 1 = 69.
  Frame f;
  Normals n;
  two_surflets({0, 0, 1}, Eigen::Vector3f(1, 0, 1).normalized(), f, n);
  const auto h = run_feature("features.sprh", "pairs: 50\nangle_bins: 4\ndistance_bins: 2", f, whole(f), &n);
  CHECK(h[0].layout == std::vector<int>{4, 4, 4, 2});
  CHECK(h[0].bins[69] == doctest::Approx(1.0));
}

TEST_CASE("exactly the same histogram under a rigid motion with the same seed and point order") {
  Eigen::Matrix3Xf p, n;
  ellipsoid(2000, {0.12f, 0.05f, 0.08f}, {0.1f, -0.05f, 1.2f}, p, n);
  const Eigen::Matrix3f R = (Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized())).toRotationMatrix();
  const Eigen::Vector3f t(0.4f, -0.3f, 0.9f);
  const Eigen::Matrix3Xf p2 = (R * p).colwise() + t, n2 = R * n;
  const Frame f1 = frame_of(p), f2 = frame_of(p2);
  const Normals m1 = make_normals(n), m2 = make_normals(n2);
  const auto a = run_feature("features.sprh", "seed: 3", f1, whole(f1), &m1);
  const auto b = run_feature("features.sprh", "seed: 3", f2, whole(f2), &m2);
  // Same pairs; rounding may move a pair lying exactly on a bin edge, nothing more.
  CHECK(l1_difference(a[0], b[0]) <= 4.0 / 10000 + 1e-6);
  // With another seed the pairs differ, but only within sampling noise.
  const auto c = run_feature("features.sprh", "seed: 4", f2, whole(f2), &m2);
  const double noise = l1_difference(a[0], c[0]);
  CHECK(noise > 0.0);
  CHECK(noise < 0.4);
}

TEST_CASE("normals estimated on the segment: invariant under a rotation about the camera") {
  // The half of an ellipsoid the camera sees: estimated normals are turned towards the camera,
  // which is outwards there.
  Eigen::Matrix3Xf all, all_n;
  ellipsoid(6000, {0.12f, 0.06f, 0.09f}, {0.0f, 0.0f, 1.0f}, all, all_n);
  std::vector<Eigen::Index> near;
  for (Eigen::Index i = 0; i < all.cols(); ++i)
    if (all(2, i) < 1.0f) near.push_back(i);
  Eigen::Matrix3Xf p(3, static_cast<Eigen::Index>(near.size())), n(3, static_cast<Eigen::Index>(near.size()));
  for (std::size_t k = 0; k < near.size(); ++k) {
    p.col(static_cast<Eigen::Index>(k)) = all.col(near[k]);
    n.col(static_cast<Eigen::Index>(k)) = all_n.col(near[k]);
  }
  const Eigen::Matrix3f R = Eigen::AngleAxisf(0.4f, Eigen::Vector3f(0, 1, 0.2f).normalized()).toRotationMatrix();
  const Frame f1 = frame_of(p), f2 = frame_of(R * p);
  const auto a = run_feature("features.sprh", "normal_radius: 0.03", f1, whole(f1));
  const auto b = run_feature("features.sprh", "normal_radius: 0.03", f2, whole(f2));
  check_normalised(a[0]);
  CHECK(l1_difference(a[0], b[0]) < 0.05);
  // And the estimated normals describe the same shape as the true ones, up to sampling noise.
  const Normals truth = make_normals(n);
  const auto c = run_feature("features.sprh", "normal_radius: 0.03", f1, whole(f1), &truth);
  const double estimated_vs_true = l1_difference(a[0], c[0]);
  MESSAGE("SPRH L1, estimated vs true normals: " << estimated_vs_true);
  CHECK(estimated_vs_true < 0.3);
}

TEST_CASE("each (sample, segment) has its own stream; the same one gives the same histogram") {
  Eigen::Matrix3Xf p, n;
  ellipsoid(1000, {0.1f, 0.07f, 0.05f}, {0, 0, 1}, p, n);
  const Frame f = frame_of(p);
  const Normals m = make_normals(n);
  Segments two = whole(f);
  two.push_back(two[0]);
  const auto a = run_feature("features.sprh", "pairs: 2000", f, two, &m, 5);
  const auto b = run_feature("features.sprh", "pairs: 2000", f, two, &m, 5);
  const auto c = run_feature("features.sprh", "pairs: 2000", f, two, &m, 6);
  REQUIRE(a.size() == 2);
  CHECK(l1_difference(a[0], b[0]) == 0.0);
  CHECK(l1_difference(a[1], b[1]) == 0.0);
  CHECK(l1_difference(a[0], a[1]) > 0.0);  // the second segment samples other pairs
  CHECK(l1_difference(a[0], c[0]) > 0.0);  // another sample too
}

TEST_CASE("linear spreading keeps the histogram normalised and smooths it") {
  Eigen::Matrix3Xf p, n;
  ellipsoid(1000, {0.1f, 0.07f, 0.05f}, {0, 0, 1}, p, n);
  const Frame f = frame_of(p);
  const Normals m = make_normals(n);
  const auto plain = run_feature("features.sprh", "angle_bins: 3\ndistance_bins: 3", f, whole(f), &m);
  const auto spread =
      run_feature("features.sprh", "angle_bins: 3\ndistance_bins: 3\nspreading: linear", f, whole(f), &m);
  check_normalised(spread[0]);
  CHECK(spread[0].layout == std::vector<int>{3, 3, 3, 3});
  CHECK((spread[0].bins.array() > 0).count() >= (plain[0].bins.array() > 0).count());
  CHECK(spread[0].bins.maxCoeff() < plain[0].bins.maxCoeff());
}

TEST_CASE("degenerate segments give the uniform histogram; NaN points are skipped") {
  Frame f = make_frame({{0, 0, 1, 1, 1, 1}});
  auto h = run_feature("features.sprh", "angle_bins: 2\ndistance_bins: 2", f, whole(f));
  check_normalised(h[0]);
  CHECK(h[0].bins[0] == doctest::Approx(1.0 / 16));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Frame g = make_frame({{nan, nan, nan, 0, 0, 0}, {0, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0}});
  Eigen::Matrix3Xf nn(3, 3);
  nn.col(0) = Eigen::Vector3f(0, 0, 1);  // belongs to the NaN point: unused
  nn.col(1) = Eigen::Vector3f(0, 0, 1), nn.col(2) = Eigen::Vector3f(0, 1, 0);
  const Normals m = make_normals(nn);
  h = run_feature("features.sprh", "pairs: 20", g, whole(g), &m);
  CHECK(h[0].bins[304] == doctest::Approx(1.0));  // as the hand-computed pair above
}

TEST_CASE("bad inputs name the problem") {
  const Frame f = make_frame({{0, 0, 1, 1, 1, 1}});
  Segments bad(1);
  bad[0].indices = {0, 7};
  CHECK_THROWS_WITH_AS(run_feature("features.sprh", "", f, bad), doctest::Contains("outside the frame's cloud"), Error);
  Eigen::Matrix3Xf nn(3, 2);
  nn.setZero();
  const Normals two = make_normals(nn);
  CHECK_THROWS_WITH_AS(run_feature("features.sprh", "", f, whole(f), &two), doctest::Contains("normals have 2"), Error);
  CHECK_THROWS_AS(NodeHarness(plugin_registry(), "features.sprh", "angle_bins: 0"), ConfigErrors);
}
