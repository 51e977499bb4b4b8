#pragma once
// Bin-by-bin metrics share one shape: a function of two equally long arrays, applied to a pair or
// to a query against every row of a model matrix (the nearest-neighbour hot loop). Each row is
// one contiguous Eigen array expression, which Eigen vectorises.
#include <Eigen/Core>
#include <string>

#include "homesight/components/metric.h"
#include "homesight/error.h"

namespace homesight::metrics {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstArray = Eigen::Map<const Eigen::ArrayXf>;

inline ConstArray array_of(const Eigen::Ref<const Eigen::VectorXf>& v) { return ConstArray(v.data(), v.size()); }
inline ConstArray row_of(const Eigen::Ref<const Matrix>& m, Eigen::Index i) {
  return ConstArray(m.data() + i * m.outerStride(), m.cols());
}

inline void check_pair(const char* metric, Eigen::Index a, Eigen::Index b) {
  if (a != b)
    throw data_error(std::string("metric ") + metric + ": histograms of " + std::to_string(a) + " and " +
                     std::to_string(b) + " bins cannot be compared");
}
inline void check_query(const char* metric, Eigen::Index query, Eigen::Index cols, Eigen::Index rows,
                        Eigen::Index out) {
  check_pair(metric, query, cols);
  if (out != rows)
    throw internal_error(std::string("metric ") + metric + ": " + std::to_string(rows) + " models but room for " +
                         std::to_string(out) + " distances");
}

// A DistanceMetric from a kernel `static float K::apply(const A& a, const B& b)` on arrays.
template <class K>
class BinWiseMetric : public DistanceMetric {
 public:
  float distance(const Eigen::Ref<const Eigen::VectorXf>& a,
                 const Eigen::Ref<const Eigen::VectorXf>& b) const override {
    check_pair(K::name, a.size(), b.size());
    return K::apply(array_of(a), array_of(b));
  }
  void distances(const Eigen::Ref<const Eigen::VectorXf>& query, const Eigen::Ref<const Matrix>& models,
                 Eigen::Ref<Eigen::VectorXf> out) const override {
    check_query(K::name, query.size(), models.cols(), models.rows(), out.size());
    const ConstArray q = array_of(query);
    for (Eigen::Index i = 0; i < models.rows(); ++i) out[i] = K::apply(q, row_of(models, i));
  }
};

}  // namespace homesight::metrics
