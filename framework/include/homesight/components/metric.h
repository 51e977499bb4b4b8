#pragma once
// Distance metrics between histograms (thesis §2.4): components of kind "metric", chosen by a
// node parameter (`metric: squared_chord`).
#include <Eigen/Core>

#include "homesight/component.h"

namespace homesight {

class DistanceMetric : public Component {
 public:
  ~DistanceMetric() override;
  // Distance between two histograms of the same layout.
  virtual float distance(const Eigen::Ref<const Eigen::VectorXf>& a,
                         const Eigen::Ref<const Eigen::VectorXf>& b) const = 0;
  // Distances from `query` to every row of `models` (rows = histograms): the nearest-neighbour
  // hot loop, so implementations vectorise it. Row-major so one model is one contiguous row.
  virtual void distances(
      const Eigen::Ref<const Eigen::VectorXf>& query,
      const Eigen::Ref<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>& models,
      Eigen::Ref<Eigen::VectorXf> out) const;
  virtual bool symmetric() const { return true; }
  // Called once with the histogram layout before use, for cross-bin metrics (EMD, diffusion).
  virtual void set_layout(const std::vector<int>& layout) { (void)layout; }
};

}  // namespace homesight
