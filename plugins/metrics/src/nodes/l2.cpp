// l2: the Euclidean distance between histograms.
#include <cmath>

#include "homesight/registry.h"
#include "kernels/bin_wise.h"

namespace homesight::metrics {
namespace {

// Minkowski L2 distance (thesis eq. 2.11): d(H, K) = sqrt(Σ_i (h_i − k_i)²).
struct L2 {
  static constexpr const char* name = "l2";
  template <class A, class B>
  static float apply(const A& h, const B& k) {
    return std::sqrt((h - k).square().sum());
  }
};

}  // namespace

void register_l2(Registry& r) {
  r.component<BinWiseMetric<L2>>("metric", "l2", "Euclidean distance sqrt(Σ (h_i − k_i)²) (thesis eq. 2.11)");
}

}  // namespace homesight::metrics
