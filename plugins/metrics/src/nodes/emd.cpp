// emd: the earth mover's distance between histograms.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <vector>

#include "homesight/registry.h"
#include "kernels/bin_wise.h"

namespace homesight::metrics {
namespace {

// Earth mover's distance (thesis §2.4.3, Rubner et al. 2000): the least work to turn one
// histogram into the other, moving mass between bins at a ground distance equal to the
// Euclidean distance between the bin centres, in bins (neighbouring bins are 1 apart) on the
// histogram's grid (set_layout). A 1-D grid has the closed form Σ_i |H_i − K_i| over the
// cumulative histograms; a multi-dimensional one is solved by OpenCV's cv::EMD (a transportation
// simplex: seconds for a 625-bin SPRH pair — fine for studies, not for large nearest-neighbour
// runs). Histograms of different mass are compared as cv::EMD does (work divided by the flow).
class Emd : public DistanceMetric {
 public:
  void set_layout(const std::vector<int>& layout) override { layout_ = layout; }

  float distance(const Eigen::Ref<const Eigen::VectorXf>& a,
                 const Eigen::Ref<const Eigen::VectorXf>& b) const override {
    check_pair("emd", a.size(), b.size());
    const std::vector<int> grid = grid_for(a.size());
    const double ma = a.cast<double>().sum(), mb = b.cast<double>().sum();
    if (grid.size() == 1 && std::abs(ma - mb) <= 1e-6 * std::max(ma, mb)) {
      double cum = 0, work = 0;
      for (Eigen::Index i = 0; i < a.size(); ++i) {
        cum += static_cast<double>(a[i]) - static_cast<double>(b[i]);
        work += std::abs(cum);
      }
      return static_cast<float>(ma > 0 ? work / ma : 0.0);
    }
    if (!(ma > 0) || !(mb > 0)) return 0.0f;
    const cv::Mat sa = signature(a, grid), sb = signature(b, grid);
    return cv::EMD(sa, sb, cv::DIST_L2);
  }

  bool symmetric() const override { return true; }

 private:
  // The layout when it fits the histogram, else one dimension.
  std::vector<int> grid_for(Eigen::Index bins) const {
    const long long product = std::accumulate(layout_.begin(), layout_.end(), 1LL, std::multiplies<long long>());
    if (!layout_.empty() && product == bins) return layout_;
    return {static_cast<int>(bins)};
  }
  // OpenCV signature: one row per non-empty bin, its weight then its grid coordinates.
  static cv::Mat signature(const Eigen::Ref<const Eigen::VectorXf>& h, const std::vector<int>& grid) {
    int rows = 0;
    for (Eigen::Index i = 0; i < h.size(); ++i) rows += h[i] > 0;
    cv::Mat s(rows, 1 + static_cast<int>(grid.size()), CV_32F);
    int r = 0;
    for (Eigen::Index i = 0; i < h.size(); ++i) {
      if (!(h[i] > 0)) continue;
      s.at<float>(r, 0) = h[i];
      Eigen::Index rest = i;
      for (std::size_t d = grid.size(); d-- > 0;) {
        s.at<float>(r, 1 + static_cast<int>(d)) = static_cast<float>(rest % grid[d]);
        rest /= grid[d];
      }
      ++r;
    }
    return s;
  }

  std::vector<int> layout_;
};

}  // namespace

void register_emd(Registry& r) {
  r.component<Emd>("metric", "emd",
                   "earth mover's distance, ground distance = Euclidean distance between bin centres in bins "
                   "(thesis §2.4.3); exact and fast on 1-D histograms, slow (OpenCV transportation simplex) on "
                   "multi-dimensional ones");
}

}  // namespace homesight::metrics
