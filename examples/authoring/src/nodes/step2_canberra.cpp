// Step 2, a component: the Canberra distance, registered as a `metric`. Any node with a
// `component:metric` parameter can choose it by name (`metric: ladder_canberra`): the
// classifiers plugin's classifiers.knn as well as step 3's ladder.nearest_centroid.
#include "homesight/components/metric.h"
#include "homesight/registry.h"

namespace ladder {
namespace {

class CanberraMetric : public homesight::DistanceMetric {
 public:
  // Σ |a_i − b_i| / (a_i + b_i), over the bins where a_i + b_i > 0. Each bin counts in [0, 1], so
  // a difference in a sparse bin weighs as much as one in a full bin.
  float distance(const Eigen::Ref<const Eigen::VectorXf>& a,
                 const Eigen::Ref<const Eigen::VectorXf>& b) const override {
    const Eigen::ArrayXf sum = a.array() + b.array();
    const Eigen::ArrayXf diff = (a.array() - b.array()).abs();
    return (sum > 0.0f).select(diff / sum.max(1e-30f), 0.0f).sum();
  }
};

}  // namespace

void register_step2(homesight::Registry& r) {
  r.component<CanberraMetric>("metric", "ladder_canberra", "Canberra distance Σ |h_i − k_i| / (h_i + k_i)");
}

}  // namespace ladder
