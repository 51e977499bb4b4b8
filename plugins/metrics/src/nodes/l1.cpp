// l1: the city-block distance between histograms.
#include "homesight/registry.h"
#include "kernels/bin_wise.h"

namespace homesight::metrics {
namespace {

// Minkowski L1 distance (thesis §2.4, eq. 2.11 with p = 1): d(H, K) = Σ_i |h_i − k_i|.
struct L1 {
  static constexpr const char* name = "l1";
  template <class A, class B>
  static float apply(const A& h, const B& k) {
    return (h - k).abs().sum();
  }
};

}  // namespace

void register_l1(Registry& r) {
  r.component<BinWiseMetric<L1>>("metric", "l1", "city-block distance Σ |h_i − k_i| (thesis §2.4, Minkowski p = 1)");
}

}  // namespace homesight::metrics
