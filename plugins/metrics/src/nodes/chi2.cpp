// chi2: the χ² statistic between histograms.
#include <limits>

#include "homesight/registry.h"
#include "kernels/bin_wise.h"

namespace homesight::metrics {
namespace {

// χ² statistic (thesis eq. 2.12–2.13, Puzicha et al. 1997): d(H, K) = Σ_i (h_i − m_i)² / m_i with
// m_i = (h_i + k_i)/2, i.e. Σ_i (h_i − k_i)² / (2 (h_i + k_i)); a bin empty in both adds 0 (0/0 = 0).
// For L1-normalised histograms it lies in [0, 1].
struct Chi2 {
  static constexpr const char* name = "chi2";
  template <class A, class B>
  static float apply(const A& h, const B& k) {
    // Where h + k = 0 the numerator is 0 too, so dividing by the smallest float gives the 0 we want.
    return 0.5f * ((h - k).square() / (h + k).max(std::numeric_limits<float>::min())).sum();
  }
};

}  // namespace

void register_chi2(Registry& r) {
  r.component<BinWiseMetric<Chi2>>(
      "metric", "chi2", "χ² statistic Σ (h_i − m_i)²/m_i with m_i = (h_i + k_i)/2, 0/0 = 0 (thesis eq. 2.12–2.13)");
}

}  // namespace homesight::metrics
