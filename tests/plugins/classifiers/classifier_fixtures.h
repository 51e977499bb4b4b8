#pragma once
// Small helpers shared by the classifiers tests: histograms, training samples, a plain L2 metric
// that needs no plugin.
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "homesight/components/metric.h"
#include "homesight/harness.h"
#include "homesight/types/frame.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"
#include "homesight/types/segment.h"
#include "test_support.h"

namespace homesight::test {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Euclidean distance, defined here so the selection tests do not depend on the metrics plugin.
class TestL2 : public DistanceMetric {
 public:
  float distance(const Eigen::Ref<const Eigen::VectorXf>& a,
                 const Eigen::Ref<const Eigen::VectorXf>& b) const override {
    return (a - b).norm();
  }
};

inline Eigen::VectorXf vec(std::initializer_list<float> v) {
  Eigen::VectorXf x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (float f : v) x[i++] = f;
  return x;
}

inline Histogram histogram(const Eigen::VectorXf& bins, const std::string& feature = "toy") {
  Histogram h;
  h.bins = bins;
  h.layout = {static_cast<int>(bins.size())};
  h.feature = feature;
  return h;
}

inline Frame labelled_frame(const std::string& label, double angle = 0.0, double distance = 1.0) {
  Frame f;
  f.object_label = label;
  f.viewing_angle = angle;
  f.distance = distance;
  return f;
}

// A training sample with one segment (no `segments` port connected): ground truth on the frame.
inline TrainingSample training_sample(NodeHarness& h, const std::string& id, const Eigen::VectorXf& bins,
                                      const std::string& label, double angle = 0.0, double distance = 1.0,
                                      const std::string& feature = "toy") {
  SampleInfo info;
  info.id = id;
  TrainingSample s = h.training_sample(info);
  s.inputs.add(s.inputs.slot("histograms"), Value::make(Histograms{histogram(bins, feature)}));
  s.inputs.add(s.inputs.slot("frame"), Value::make(labelled_frame(label, angle, distance)));
  return s;
}

// Scores of one query histogram (one segment).
inline Scores classify(NodeHarness& h, const Eigen::VectorXf& bins, const std::string& feature = "toy") {
  h.input("histograms", Value::make(Histograms{histogram(bins, feature)}));
  auto out = h.process();
  const auto& list = out.get<ScoresList>("scores");
  REQUIRE(list.size() == 1);
  return list[0];
}

inline float score_of(const Scores& s, const std::string& label) {
  for (std::size_t i = 0; i < s.labels.size(); ++i)
    if (s.labels[i] == label) return s.values[static_cast<Eigen::Index>(i)];
  FAIL("no label " << label);
  return -1;
}

inline std::string state_of(NodeHarness& h) {
  std::ostringstream os;
  h.node().save_state(os);
  return os.str();
}

inline void load_state(NodeHarness& h, const std::string& bytes) {
  std::istringstream is(bytes);
  h.node().load_state(is);
}

// A random L1-normalised histogram; `zeros` is the share of empty bins.
inline Eigen::VectorXf random_histogram(std::mt19937& rng, int bins, double zeros = 0.3) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Eigen::VectorXf h(bins);
  for (int i = 0; i < bins; ++i) h[i] = u(rng) < zeros ? 0.0f : u(rng);
  if (h.sum() == 0) h[0] = 1;
  return h / h.sum();
}

}  // namespace homesight::test
