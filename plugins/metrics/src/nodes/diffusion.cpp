// diffusion: the diffusion distance between histograms.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <vector>

#include "homesight/registry.h"
#include "kernels/bin_wise.h"

namespace homesight::metrics {
namespace {

// Diffusion distance (thesis eq. 2.18, Ling & Okada 2006): with d_0 = H − K on the histogram's
// grid and d_l = [d_{l−1} ∗ G_σ]↓2 (a Gaussian of standard deviation σ bins along every
// dimension, then keeping every second bin), K(H, K) = Σ_l ‖d_l‖₁ over the levels until every
// dimension has one bin. The filter mirrors at the edges (the edge bin repeated), which keeps the
// mass of d_l. A cross-bin metric: set_layout gives the grid (one dimension without it).
class Diffusion : public DistanceMetric {
 public:
  explicit Diffusion(double sigma = 0.5) : sigma_(sigma) {
    const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
    kernel_.resize(static_cast<std::size_t>(2 * radius + 1));
    double sum = 0;
    for (int x = -radius; x <= radius; ++x)
      sum += kernel_[static_cast<std::size_t>(x + radius)] = std::exp(-0.5 * x * x / (sigma * sigma));
    for (double& w : kernel_) w /= sum;
  }

  void set_layout(const std::vector<int>& layout) override { layout_ = layout; }
  double sigma() const { return sigma_; }

  float distance(const Eigen::Ref<const Eigen::VectorXf>& a,
                 const Eigen::Ref<const Eigen::VectorXf>& b) const override {
    check_pair("diffusion", a.size(), b.size());
    std::vector<int> dims = grid_for(a.size());
    std::vector<double> d(static_cast<std::size_t>(a.size()));
    for (Eigen::Index i = 0; i < a.size(); ++i)
      d[static_cast<std::size_t>(i)] = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    double total = l1(d);
    while (std::any_of(dims.begin(), dims.end(), [](int n) { return n > 1; })) {
      for (std::size_t axis = 0; axis < dims.size(); ++axis)
        if (dims[axis] > 1) smooth_and_halve(d, dims, axis);
      total += l1(d);
    }
    return static_cast<float>(total);
  }

 private:
  static double l1(const std::vector<double>& d) {
    return std::accumulate(d.begin(), d.end(), 0.0, [](double s, double v) { return s + std::abs(v); });
  }
  std::vector<int> grid_for(Eigen::Index bins) const {
    const long long product = std::accumulate(layout_.begin(), layout_.end(), 1LL, std::multiplies<long long>());
    if (!layout_.empty() && product == bins) return layout_;
    return {static_cast<int>(bins)};
  }
  // Filter along one axis of the row-major grid, then keep its even positions.
  void smooth_and_halve(std::vector<double>& d, std::vector<int>& dims, std::size_t axis) const {
    const int n = dims[axis], half = (n + 1) / 2;
    const int radius = static_cast<int>(kernel_.size() / 2);
    std::size_t inner = 1, outer = 1;
    for (std::size_t k = axis + 1; k < dims.size(); ++k) inner *= static_cast<std::size_t>(dims[k]);
    for (std::size_t k = 0; k < axis; ++k) outer *= static_cast<std::size_t>(dims[k]);
    std::vector<double> out(outer * static_cast<std::size_t>(half) * inner, 0.0);
    auto mirror = [n](int i) {  // symmetric extension: ... 1 0 | 0 1 ... n−1 | n−1 n−2 ...
      while (i < 0 || i >= n) i = i < 0 ? -i - 1 : 2 * n - i - 1;
      return i;
    };
    for (std::size_t o = 0; o < outer; ++o)
      for (int j = 0; j < half; ++j)
        for (std::size_t in = 0; in < inner; ++in) {
          double s = 0;
          for (int t = -radius; t <= radius; ++t) {
            const int src = mirror(2 * j + t);
            s += kernel_[static_cast<std::size_t>(t + radius)] *
                 d[(o * static_cast<std::size_t>(n) + static_cast<std::size_t>(src)) * inner + in];
          }
          out[(o * static_cast<std::size_t>(half) + static_cast<std::size_t>(j)) * inner + in] = s;
        }
    d.swap(out);
    dims[axis] = half;
  }

  double sigma_;
  std::vector<double> kernel_;
  std::vector<int> layout_;
};

template <int TenthsOfBin>
class DiffusionWith : public Diffusion {
 public:
  DiffusionWith() : Diffusion(TenthsOfBin / 10.0) {}
};

}  // namespace

void register_diffusion(Registry& r) {
  r.component<DiffusionWith<5>>(
      "metric", "diffusion", "diffusion distance with a Gaussian of σ = 0.5 bins (thesis eq. 2.18, Ling & Okada 2006)");
  r.component<DiffusionWith<10>>("metric", "diffusion_sigma1", "diffusion distance with σ = 1 bin (thesis eq. 2.18)");
  r.component<DiffusionWith<20>>("metric", "diffusion_sigma2", "diffusion distance with σ = 2 bins (thesis eq. 2.18)");
}

}  // namespace homesight::metrics
