// FLANN kd-tree radius search for the thesis' metrics (used by the bounded search, §6.3.3).
#include "flann_index.h"

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>

#include <algorithm>
#include <cmath>

namespace homesight::classifiers {

namespace {

// The Jeffreys divergence as the metrics plugin defines it (thesis eq. 2.14–2.15, an empty bin
// counting as 1e-6), in FLANN's distance-functor form.
struct JeffreysFunctor {
  typedef bool is_kdtree_distance;
  typedef float ElementType;
  typedef float ResultType;
  static float term(float a, float b) {
    const float fa = a > 0.0f ? a : 1e-6f, fb = b > 0.0f ? b : 1e-6f;
    return (fa - fb) * (std::log(fa) - std::log(fb));
  }
  template <typename I1, typename I2>
  ResultType operator()(I1 a, I2 b, size_t size, ResultType worst_dist = -1) const {
    ResultType r = 0;
    for (size_t i = 0; i < size; ++i) {
      r += term(static_cast<float>(a[i]), static_cast<float>(b[i]));
      if ((i & 31) == 31 && worst_dist > 0 && r > worst_dist) return r;
    }
    return r;
  }
  template <typename U, typename V>
  ResultType accum_dist(const U& a, const V& b, int) const {
    return term(static_cast<float>(a), static_cast<float>(b));
  }
};

// How a metric's distance maps to its FLANN functor's value.
enum class Scale { Same, Squared, Doubled };

// What the tree indexes: the histograms, or their element-wise square roots (the squared chord
// of a and b is the squared L2 distance of √a and √b, so FLANN's vectorised L2 searches it without
// a square root per bin and pair).
enum class Transform { None, Sqrt };

RowMatrix transformed(const RowMatrix& m, Transform t) {
  if (t == Transform::None) return m;
  return m.array().max(0.0f).sqrt().matrix();
}

template <class Distance>
class FlannRadiusIndex : public RadiusIndex {
 public:
  FlannRadiusIndex(const RowMatrix& models, Scale scale, Transform transform = Transform::None)
      : data_(transformed(models, transform)),
        index_(flann::Matrix<float>(data_.data(), static_cast<size_t>(data_.rows()), static_cast<size_t>(data_.cols())),
               flann::KDTreeSingleIndexParams(10, true)),
        scale_(scale),
        transform_(transform) {
    index_.buildIndex();
  }

  void candidates(const float* query_in, float radius, std::vector<int>& out,
                  std::vector<float>& distances) const override {
    const float* query = query_in;
    std::vector<float> q;
    if (transform_ == Transform::Sqrt) {
      q.resize(static_cast<size_t>(data_.cols()));
      for (size_t i = 0; i < q.size(); ++i) q[i] = std::sqrt(std::max(0.0f, query_in[i]));
      query = q.data();
    }
    // Widen by 0.1% (and a hair for zero thresholds): FLANN sums in its own order.
    float r = radius * 1.001f + 1e-7f;
    if (scale_ == Scale::Squared) r = r * r;
    if (scale_ == Scale::Doubled) r = 2.0f * r;
    flann::RadiusResultSet<float> result(r);
    flann::SearchParams params;
    params.eps = 0.0f;
    params.sorted = false;
    index_.findNeighbors(result, query, params);
    const size_t n = result.size();
    std::vector<size_t> idx(n);
    std::vector<float> dist(n);
    if (n) result.copy(idx.data(), dist.data(), n, false);
    out.clear();
    distances.clear();
    for (size_t k = 0; k < n; ++k) {
      out.push_back(static_cast<int>(idx[k]));
      const float d = dist[k];
      distances.push_back(scale_ == Scale::Squared   ? std::sqrt(std::max(0.0f, d))
                          : scale_ == Scale::Doubled ? 0.5f * d
                                                     : d);
    }
  }

 private:
  RowMatrix data_;  // the kd-tree reads rows from here while building
  flann::KDTreeSingleIndex<Distance> index_;
  Scale scale_;
  Transform transform_;
};

}  // namespace

std::vector<std::string> flann_metrics() { return {"l2", "l1", "chi2", "squared_chord", "jeffreys"}; }

std::unique_ptr<RadiusIndex> make_flann_index(const std::string& metric, const RowMatrix& models) {
  if (models.rows() == 0 || models.cols() == 0) return nullptr;
  // FLANN's L2 is the squared distance; its χ² is Σ (a−b)²/(a+b), twice ours (eq. 2.12–2.13);
  // the squared chord (eq. 2.16) Σ (√a − √b)² is FLANN's squared L2 over square-rooted histograms
  // (the same as its Hellinger functor, which would take two square roots per bin and pair).
  if (metric == "l2") return std::make_unique<FlannRadiusIndex<flann::L2<float>>>(models, Scale::Squared);
  if (metric == "l1") return std::make_unique<FlannRadiusIndex<flann::L1<float>>>(models, Scale::Same);
  if (metric == "chi2")
    return std::make_unique<FlannRadiusIndex<flann::ChiSquareDistance<float>>>(models, Scale::Doubled);
  if (metric == "squared_chord")
    return std::make_unique<FlannRadiusIndex<flann::L2<float>>>(models, Scale::Same, Transform::Sqrt);
  if (metric == "jeffreys") return std::make_unique<FlannRadiusIndex<JeffreysFunctor>>(models, Scale::Same);
  return nullptr;
}

}  // namespace homesight::classifiers
