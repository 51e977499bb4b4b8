// jeffreys: the Jeffreys divergence between histograms.
#include "homesight/registry.h"
#include "kernels/bin_wise.h"
#include "homesight/components/prepared_metric.h"

namespace homesight::metrics {
namespace {

// What an empty bin counts as, so that log never sees 0: every bin below ε counts as ε. Smaller
// than any non-empty bin of a histogram of 10⁵ samples (1e-5), so it only matters where one
// histogram is empty: such a bin adds about k_i · ln(k_i / ε), e.g. 0.1 · ln(10⁵) ≈ 1.15.
constexpr float kEmptyBin = 1e-6f;

// Jeffreys divergence (thesis eq. 2.14–2.15): the symmetrised Kullback–Leibler divergence
// d(H, K) = KL(H‖K) + KL(K‖H) = Σ_i (h_i − k_i) · ln(h_i / k_i), where a bin below ε = 1e-6
// (an empty one in particular) counts as ε so the value stays finite. Prepared form: the models' logarithms are taken
// once, leaving only the query's per call.
struct Jeffreys {
  static constexpr const char* name = "jeffreys";
  template <class A>
  static auto filled(const A& h) {
    return h.max(kEmptyBin);  // max vectorises; select does not
  }
  template <class A, class B>
  static float apply(const A& h, const B& k) {
    return ((filled(h) - filled(k)) * (filled(h).log() - filled(k).log())).sum();
  }
};

class JeffreysMetric : public BinWiseMetric<Jeffreys>, public PreparedMetric {
 public:
  // The query's logarithms once, the models' per call (prepare() saves those too).
  void distances(const Eigen::Ref<const Eigen::VectorXf>& query, const Eigen::Ref<const Matrix>& models,
                 Eigen::Ref<Eigen::VectorXf> out) const override {
    check_query(Jeffreys::name, query.size(), models.cols(), models.rows(), out.size());
    const Eigen::ArrayXf q = Jeffreys::filled(array_of(query));
    const Eigen::ArrayXf log_q = q.log();
    for (Eigen::Index i = 0; i < models.rows(); ++i) {
      const auto k = Jeffreys::filled(row_of(models, i));
      out[i] = ((q - k) * (log_q - k.log())).sum();
    }
  }
  Matrix prepare(const Eigen::Ref<const Matrix>& models) const override {
    return Jeffreys::filled(models.array()).log().matrix();
  }
  void prepared_distances(const Eigen::Ref<const Eigen::VectorXf>& query, const Eigen::Ref<const Matrix>& models,
                          const Eigen::Ref<const Matrix>& prepared, Eigen::Ref<Eigen::VectorXf> out) const override {
    check_query(Jeffreys::name, query.size(), models.cols(), models.rows(), out.size());
    check_query(Jeffreys::name, query.size(), prepared.cols(), prepared.rows(), out.size());
    const Eigen::ArrayXf q = Jeffreys::filled(array_of(query));
    const Eigen::ArrayXf log_q = q.log();
    for (Eigen::Index i = 0; i < models.rows(); ++i)
      out[i] = ((q - Jeffreys::filled(row_of(models, i))) * (log_q - row_of(prepared, i))).sum();
  }
};

}  // namespace

void register_jeffreys(Registry& r) {
  r.component<JeffreysMetric>(
      "metric", "jeffreys",
      "Jeffreys divergence Σ (h_i − k_i) ln(h_i / k_i), bins below 1e-6 (empty ones) counted as 1e-6 "
      "(thesis eq. 2.14–2.15)");
}

}  // namespace homesight::metrics
