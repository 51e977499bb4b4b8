// Algorithms 3 and 4 of thesis §6.3.2: neighbourhoods from physical distance, greedy cover.
#include "model_selection.h"

#include <cmath>

#include "homesight/components/prepared_metric.h"

namespace homesight::classifiers {

RowMatrix pairwise_distances(const RowMatrix& h, const DistanceMetric& metric) {
  const Eigen::Index n = h.rows();
  RowMatrix d(n, n);
  const auto* prepared = dynamic_cast<const PreparedMetric*>(&metric);
  const RowMatrix prep = prepared ? prepared->prepare(h) : RowMatrix();
  Eigen::VectorXf out(n), q(h.cols());
  for (Eigen::Index j = 0; j < n; ++j) {
    q = h.row(j).transpose();
    if (prepared)
      prepared->prepared_distances(q, h, prep, out);
    else
      metric.distances(q, h, out);
    d.row(j) = out.transpose();
  }
  return d;
}

// Algorithm 3 (thesis §6.3.2): thresholds by eq. 6.2, neighbourhoods by eq. 6.3.
Neighbourhoods neighbourhoods(const RowMatrix& d, const std::vector<ExampleFacts>& facts, double physical_threshold) {
  const std::size_t n = facts.size();
  Neighbourhoods nb;
  nb.threshold.assign(n, 0.0f);
  nb.neighbours.assign(n, {});
  nb.variance.assign(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    // eq. 6.2: the largest feature distance to a physical neighbour (same angle, |Δd| ≤ threshold;
    // parts of views are neighbours only of parts cut alike).
    float t = 0.0f;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || facts[j].angle != facts[i].angle || facts[j].variant != facts[i].variant) continue;
      // Written so that an unknown (NaN) distance is nobody's physical neighbour.
      if (!(std::abs(facts[j].distance - facts[i].distance) <= physical_threshold)) continue;
      t = std::max(t, d(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)));
    }
    nb.threshold[i] = t;
    // eq. 6.3: every other example of the object, at any angle, within that threshold.
    double sum = 0, sum2 = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const float dj = d(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i));
      if (dj <= t) {
        nb.neighbours[i].push_back(static_cast<int>(j));
        sum += dj, sum2 += double(dj) * dj;
      }
    }
    const double k = static_cast<double>(nb.neighbours[i].size());
    if (k > 0) nb.variance[i] = static_cast<float>(std::max(0.0, sum2 / k - (sum / k) * (sum / k)));
  }
  return nb;
}

// Algorithm 4 (thesis §6.3.2): the greedy cover of the neighbourhoods.
std::vector<int> greedy_cover(const Neighbourhoods& nb) {
  const std::size_t n = nb.neighbours.size();
  std::vector<char> redundant(n, 0), kept(n, 0);
  std::vector<int> picks;
  for (;;) {
    int best = -1;
    std::size_t best_gain = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (redundant[i] || kept[i]) continue;
      std::size_t gain = 0;
      for (int j : nb.neighbours[i])
        gain += !redundant[static_cast<std::size_t>(j)] && !kept[static_cast<std::size_t>(j)];
      if (best < 0 || gain > best_gain ||
          (gain == best_gain && nb.variance[i] < nb.variance[static_cast<std::size_t>(best)])) {
        best = static_cast<int>(i);
        best_gain = gain;
      }
    }
    if (best < 0) break;  // every example is kept or redundant
    // Stop when the best pick covers ≤ 1 example; but an object always keeps one model.
    if (best_gain <= 1 && !picks.empty()) break;
    kept[static_cast<std::size_t>(best)] = 1;
    picks.push_back(best);
    for (int j : nb.neighbours[static_cast<std::size_t>(best)])
      if (!kept[static_cast<std::size_t>(j)]) redundant[static_cast<std::size_t>(j)] = 1;
    if (best_gain <= 1) break;  // that was the object's one guaranteed model
  }
  return picks;
}

ObjectSelection select_models(const RowMatrix& histograms, const std::vector<ExampleFacts>& facts,
                              const DistanceMetric& metric, double physical_threshold) {
  ObjectSelection s;
  s.examples = facts.size();
  if (facts.empty()) return s;
  const RowMatrix d = pairwise_distances(histograms, metric);
  const Neighbourhoods nb = neighbourhoods(d, facts, physical_threshold);
  s.models = greedy_cover(nb);
  // What each pick covered, replayed in pick order.
  std::vector<char> done(facts.size(), 0);
  for (int m : s.models) done[static_cast<std::size_t>(m)] = 1;
  for (int m : s.models) {
    s.thresholds.push_back(nb.threshold[static_cast<std::size_t>(m)]);
    int c = 0;
    for (int j : nb.neighbours[static_cast<std::size_t>(m)])
      if (!done[static_cast<std::size_t>(j)]) done[static_cast<std::size_t>(j)] = 1, ++c;
    s.covered.push_back(c);
  }
  return s;
}

ObjectSelection keep_all_models(const RowMatrix& histograms, const std::vector<ExampleFacts>& facts,
                                const DistanceMetric& metric, double physical_threshold) {
  ObjectSelection s;
  s.examples = facts.size();
  if (facts.empty()) return s;
  const Neighbourhoods nb = neighbourhoods(pairwise_distances(histograms, metric), facts, physical_threshold);
  for (std::size_t i = 0; i < facts.size(); ++i) {
    s.models.push_back(static_cast<int>(i));
    s.thresholds.push_back(nb.threshold[i]);
    s.covered.push_back(0);
  }
  return s;
}

std::vector<float> exclusive_thresholds(const RowMatrix& models, const std::vector<float>& thresholds,
                                        const RowMatrix& others, const DistanceMetric& metric, double fraction) {
  std::vector<float> out = thresholds;
  if (others.rows() == 0) return out;
  Eigen::VectorXf d(others.rows()), q(models.cols());
  for (Eigen::Index m = 0; m < models.rows(); ++m) {
    q = models.row(m).transpose();
    metric.distances(q, others, d);  // d(other view, model): the order the search compares in
    const float cap = static_cast<float>(fraction * double(d.minCoeff()));
    float& t = out[static_cast<std::size_t>(m)];
    t = std::min(t, cap);
  }
  return out;
}

}  // namespace homesight::classifiers
