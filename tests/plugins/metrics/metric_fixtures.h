#pragma once
#include <memory>
#include <random>
#include <string>

#include "homesight/components/metric.h"
#include "test_support.h"

namespace homesight::test {

using ModelMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

inline std::shared_ptr<DistanceMetric> metric(const std::string& name) {
  auto m = std::dynamic_pointer_cast<DistanceMetric>(plugin_registry().create_component("metric", name));
  REQUIRE_MESSAGE(m, "no metric " << name);
  return m;
}

inline float dist(const std::string& name, std::initializer_list<float> a, std::initializer_list<float> b,
                  std::vector<int> layout = {}) {
  Eigen::VectorXf x(static_cast<Eigen::Index>(a.size())), y(static_cast<Eigen::Index>(b.size()));
  Eigen::Index i = 0;
  for (float v : a) x[i++] = v;
  i = 0;
  for (float v : b) y[i++] = v;
  auto m = metric(name);
  if (!layout.empty()) m->set_layout(layout);
  return m->distance(x, y);
}

// L1-normalised random histograms, with some empty bins.
inline ModelMatrix random_histograms(Eigen::Index rows, Eigen::Index bins, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  ModelMatrix m(rows, bins);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < bins; ++c) m(r, c) = u(gen) < 0.3f ? 0.0f : u(gen);
    m.row(r) /= m.row(r).sum();
  }
  return m;
}

inline const std::vector<std::string>& all_metrics() {
  static const std::vector<std::string> names{
      "l2", "l1", "chi2", "jeffreys", "squared_chord", "emd", "diffusion", "diffusion_sigma1", "diffusion_sigma2"};
  return names;
}

}  // namespace homesight::test
