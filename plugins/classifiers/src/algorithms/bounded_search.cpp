// Bounded search over the selected models (thesis §6.3.3): kd-tree candidates, exact admission.
#include "bounded_search.h"

#include <algorithm>

#include "homesight/components/prepared_metric.h"
#include "homesight/error.h"

namespace homesight::classifiers {

BoundedSearch::BoundedSearch(RowMatrix models, std::vector<float> thresholds,
                             std::shared_ptr<const DistanceMetric> metric, const std::string& metric_name,
                             SearchMode mode)
    : models_(std::move(models)), thresholds_(std::move(thresholds)), metric_(std::move(metric)) {
  if (static_cast<Eigen::Index>(thresholds_.size()) != models_.rows())
    throw internal_error("bounded search: " + std::to_string(models_.rows()) + " models but " +
                         std::to_string(thresholds_.size()) + " thresholds");
  prepared_metric_ = dynamic_cast<const PreparedMetric*>(metric_.get());
  if (prepared_metric_ && models_.rows()) prepared_ = prepared_metric_->prepare(models_);
  for (float t : thresholds_) radius_ = std::max(radius_, t);
  if (mode == SearchMode::Auto) mode = models_.cols() <= kAutoKdTreeMaxBins ? SearchMode::KdTree : SearchMode::Scan;
  if (mode == SearchMode::KdTree) tree_ = make_flann_index(metric_name, models_);
}

float BoundedSearch::distance_to(const Eigen::Ref<const Eigen::VectorXf>& query, Eigen::Index m) const {
  // The same call the scan makes, on a one-row view of the same memory: the same bits.
  Eigen::VectorXf out(1);
  if (prepared_metric_)
    prepared_metric_->prepared_distances(query, models_.middleRows(m, 1), prepared_.middleRows(m, 1), out);
  else
    metric_->distances(query, models_.middleRows(m, 1), out);
  return out[0];
}

void BoundedSearch::distances(const Eigen::Ref<const Eigen::VectorXf>& query, Eigen::VectorXf& out) const {
  out.resize(models_.rows());
  if (models_.rows() == 0) return;
  if (prepared_metric_)
    prepared_metric_->prepared_distances(query, models_, prepared_, out);
  else
    metric_->distances(query, models_, out);
}

std::vector<int> BoundedSearch::admitted_by_scan(const Eigen::Ref<const Eigen::VectorXf>& query) const {
  std::vector<int> hits;
  if (models_.rows() == 0) return hits;
  Eigen::VectorXf d;
  distances(query, d);
  for (Eigen::Index i = 0; i < d.size(); ++i)
    if (d[i] <= thresholds_[static_cast<std::size_t>(i)]) hits.push_back(static_cast<int>(i));
  return hits;
}

// Bounded search (thesis §6.3.3): kd-tree candidates within the largest threshold, each admitted
// when its own threshold admits the query.
std::vector<int> BoundedSearch::admitted(const Eigen::Ref<const Eigen::VectorXf>& query) const {
  if (!tree_) return admitted_by_scan(query);
  if (query.size() != models_.cols())
    throw data_error("a histogram of " + std::to_string(query.size()) + " bins against models of " +
                     std::to_string(models_.cols()));
  std::vector<int> candidates, hits;
  std::vector<float> approx;
  const Eigen::VectorXf q = query;  // contiguous for FLANN
  tree_->candidates(q.data(), radius_, candidates, approx);
  // FLANN's distance rules out the candidates clearly beyond their own threshold (by more than
  // float rounding: the same margin the search radius is widened by, and 10× its absolute part);
  // the metric itself decides the rest, so the answers are the scan's.
  std::vector<int> close;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const float t = thresholds_[static_cast<std::size_t>(candidates[k])];
    if (approx[k] <= t * 1.001f + 1e-6f) close.push_back(candidates[k]);
  }
  std::sort(close.begin(), close.end());
  for (int c : close)
    if (distance_to(query, c) <= thresholds_[static_cast<std::size_t>(c)]) hits.push_back(c);
  return hits;
}

}  // namespace homesight::classifiers
