#pragma once
// Bounded nearest-neighbour search over the selected models (thesis §6.3.3): every model has its
// own threshold, and a query is recognised by each model whose threshold admits it,
// d(query, model) ≤ threshold. A kd-tree finds the candidates within the largest threshold where
// FLANN supports the metric; otherwise (or on request) an exact vectorised scan of every model.
// Both paths compare with the metric component itself, so they give identical answers.
#include <memory>
#include <string>
#include <vector>

#include "flann_index.h"
#include "homesight/components/metric.h"
#include "homesight/components/prepared_metric.h"

namespace homesight::classifiers {

// Auto: the kd-tree up to kAutoKdTreeMaxBins bins, the scan above. Measured on three features of
// the simulated offline set (BENCHMARKS.md): with radii set by the largest model threshold the
// tree prunes little in these dimensions — SPRH 625 bins: tree 416 vs scan 212 µs per query,
// transformed RGB 96: 75 vs 53, opponent colour 256: 45 vs 54 — and the three together cost
// 738 µs of CPU by tree, 271 by scan. Small histograms (hue's 16 bins) keep the tree.
enum class SearchMode { Auto, KdTree, Scan };
constexpr Eigen::Index kAutoKdTreeMaxBins = 64;

class BoundedSearch {
 public:
  BoundedSearch() = default;
  // `metric_name` is the registered name of `metric` (it picks the FLANN functor).
  BoundedSearch(RowMatrix models, std::vector<float> thresholds, std::shared_ptr<const DistanceMetric> metric,
                const std::string& metric_name, SearchMode mode);

  // Indices of the models that admit `query`, ascending.
  std::vector<int> admitted(const Eigen::Ref<const Eigen::VectorXf>& query) const;
  std::vector<int> admitted_by_scan(const Eigen::Ref<const Eigen::VectorXf>& query) const;
  // d(query, model) for every model, by the scan's call.
  void distances(const Eigen::Ref<const Eigen::VectorXf>& query, Eigen::VectorXf& out) const;

  // d(query, model) by the metric, as admitted() compares it; and the model's threshold.
  float distance_to(const Eigen::Ref<const Eigen::VectorXf>& query, Eigen::Index model) const;
  float threshold(Eigen::Index model) const { return thresholds_[static_cast<std::size_t>(model)]; }

  bool uses_kdtree() const { return static_cast<bool>(tree_); }
  Eigen::Index size() const { return models_.rows(); }
  Eigen::Index bins() const { return models_.cols(); }
  float radius() const { return radius_; }

 private:
  RowMatrix models_, prepared_;
  std::vector<float> thresholds_;
  std::shared_ptr<const DistanceMetric> metric_;
  const PreparedMetric* prepared_metric_ = nullptr;
  std::unique_ptr<RadiusIndex> tree_;
  float radius_ = 0.0f;
};

}  // namespace homesight::classifiers
