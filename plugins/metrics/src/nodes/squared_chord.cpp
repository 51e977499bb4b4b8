// squared_chord: the squared-chord distance between histograms.
#include "homesight/registry.h"
#include "kernels/bin_wise.h"
#include "homesight/components/prepared_metric.h"

namespace homesight::metrics {
namespace {

// Squared chord (thesis eq. 2.16): d(H, K) = Σ_i (sqrt(h_i) − sqrt(k_i))². Prepared form: the
// models' square roots are taken once, leaving a squared Euclidean distance per model.
struct SquaredChord {
  static constexpr const char* name = "squared_chord";
  template <class A, class B>
  static float apply(const A& h, const B& k) {
    return (h.sqrt() - k.sqrt()).square().sum();
  }
};

class SquaredChordMetric : public BinWiseMetric<SquaredChord>, public PreparedMetric {
 public:
  // The query's square roots once, the models' per call: one sqrt per model bin.
  void distances(const Eigen::Ref<const Eigen::VectorXf>& query, const Eigen::Ref<const Matrix>& models,
                 Eigen::Ref<Eigen::VectorXf> out) const override {
    check_query(SquaredChord::name, query.size(), models.cols(), models.rows(), out.size());
    const Eigen::ArrayXf q = array_of(query).sqrt();
    for (Eigen::Index i = 0; i < models.rows(); ++i) out[i] = (q - row_of(models, i).sqrt()).square().sum();
  }
  Matrix prepare(const Eigen::Ref<const Matrix>& models) const override { return models.array().sqrt().matrix(); }
  void prepared_distances(const Eigen::Ref<const Eigen::VectorXf>& query, const Eigen::Ref<const Matrix>& models,
                          const Eigen::Ref<const Matrix>& prepared, Eigen::Ref<Eigen::VectorXf> out) const override {
    check_query(SquaredChord::name, query.size(), models.cols(), models.rows(), out.size());
    check_query(SquaredChord::name, query.size(), prepared.cols(), prepared.rows(), out.size());
    const Eigen::ArrayXf q = array_of(query).sqrt();
    for (Eigen::Index i = 0; i < prepared.rows(); ++i) out[i] = (q - row_of(prepared, i)).square().sum();
  }
};

}  // namespace

void register_squared_chord(Registry& r) {
  r.component<SquaredChordMetric>("metric", "squared_chord",
                                  "squared chord Σ (sqrt(h_i) − sqrt(k_i))² (thesis eq. 2.16)");
}

}  // namespace homesight::metrics
