// The SPRH object size: two farthest-point sweeps bound the diameter (plugins/features/src/algorithms/object_size.h).
#include <cstring>
#include <random>

#include "algorithms/object_size.h"
#include "test_support.h"

using homesight::features::object_size;

namespace {
float exact_diameter(const Eigen::Matrix3Xf& p) {
  float best = 0;
  for (Eigen::Index i = 0; i < p.cols(); ++i)
    for (Eigen::Index j = i + 1; j < p.cols(); ++j) best = std::max(best, (p.col(i) - p.col(j)).norm());
  return best;
}
}  // namespace

TEST_CASE("the sweep bound lies between half the diameter and the diameter") {
  std::mt19937 gen(7);
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xf p(3, 300);
    for (Eigen::Index i = 0; i < p.cols(); ++i) p.col(i) = Eigen::Vector3f(g(gen), 0.3f * g(gen), 2.0f * g(gen));
    const float d = exact_diameter(p), s = object_size(p);
    CHECK(s <= d + 1e-5f);
    CHECK(s >= 0.5f * d);
  }
}

TEST_CASE("the coordinate-array sweeps give the generic sweeps' size bit for bit") {
  std::mt19937 gen(3);
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (const Eigen::Index n : {2, 5, 63, 64, 65, 1000, 4099}) {
    Eigen::Matrix3Xf p(3, n);
    for (Eigen::Index i = 0; i < n; ++i) p.col(i) = Eigen::Vector3f(g(gen), 0.3f * g(gen), 2.0f * g(gen));
    // Near-ties of distance too: copies of points.
    for (Eigen::Index i = 3; i < n; i += 7) p.col(i) = p.col(i / 2);
    const Eigen::VectorXf x = p.row(0).transpose(), y = p.row(1).transpose(), z = p.row(2).transpose();
    const float a = object_size(p), b = object_size(x.data(), y.data(), z.data(), std::size_t(n));
    CHECK(std::memcmp(&a, &b, sizeof a) == 0);
  }
}

TEST_CASE("the sweep bound is exact on a line and on a box's corners") {
  Eigen::Matrix3Xf line(3, 5);
  line << 0.3f, -1.0f, 2.0f, 0.0f, 1.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  CHECK(object_size(line) == doctest::Approx(3.0));
  Eigen::Matrix3Xf box(3, 8);
  for (int i = 0; i < 8; ++i)
    box.col(i) = Eigen::Vector3f(i & 1 ? 0.4f : 0.0f, i & 2 ? 0.3f : 0.0f, i & 4 ? 1.2f : 0.0f);
  CHECK(object_size(box) == doctest::Approx(std::sqrt(0.16 + 0.09 + 1.44)));
  Eigen::Matrix3Xf one(3, 1);
  one << 1, 2, 3;
  CHECK(object_size(one) == 0.0f);
}
