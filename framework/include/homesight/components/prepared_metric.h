#pragma once
// An optional second interface for distance metrics whose per-model work can be done once for a
// fixed set of models (Jeffreys: the models' logarithms; squared chord: their square roots).
// A nearest-neighbour classifier that keeps its models asks for it with dynamic_cast:
//
//   if (auto* p = dynamic_cast<const PreparedMetric*>(metric.get())) {
//     auto prep = p->prepare(models);                        // once
//     p->prepared_distances(query, models, prep, out);       // per query
//   } else metric->distances(query, models, out);
#include <Eigen/Core>

namespace homesight {

class PreparedMetric {
 public:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  virtual ~PreparedMetric();
  // Per-model data for `models` (rows = histograms); opaque to the caller, one row per model.
  virtual Matrix prepare(const Eigen::Ref<const Matrix>& models) const = 0;
  // The same values as DistanceMetric::distances(query, models, out), faster: `prepared` is
  // prepare(models) for these very models.
  virtual void prepared_distances(const Eigen::Ref<const Eigen::VectorXf>& query,
                                  const Eigen::Ref<const Matrix>& models, const Eigen::Ref<const Matrix>& prepared,
                                  Eigen::Ref<Eigen::VectorXf> out) const = 0;
};

}  // namespace homesight
