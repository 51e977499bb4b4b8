// features.sprh: the surflet-pair-relation histogram (Wahl et al. 2003; thesis §3.3.7, §5.3.4).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "algorithms/object_size.h"
#include "algorithms/rng.h"
#include "algorithms/surface.h"
#include "algorithms/surflets.h"
#include "homesight/kernels/simd.h"
#include "homesight/registry.h"
#include "kernels/surflet_pairs.h"
#include "nodes/feature_node.h"

namespace homesight::features {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// The largest of v[0 .. n) (finite), eight running maxima side by side: a maximum does not
// depend on the order, and one running maximum would wait on itself at every element.
float largest(const float* v, std::size_t n) {
  float m[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t k = 0;
  for (; k + 8 <= n; k += 8)
    for (int j = 0; j < 8; ++j) m[j] = v[k + j] > m[j] ? v[k + j] : m[j];
  for (; k < n; ++k) m[0] = v[k] > m[0] ? v[k] : m[0];
  return *std::max_element(m, m + 8);
}

class Sprh : public FeatureNode {
 public:
  Sprh() : FeatureNode(true) {}

  static void declare(Contract& c) {
    c.doc(
        "Surflet-pair-relation histogram (thesis §3.3.7, §5.3.4; Wahl et al. 2003): for random pairs of oriented "
        "points of the segment, the angles α, φ, θ and the distance d between the points (divided by the object's "
        "size) are quantised into angle_bins³ × distance_bins bins. Layout {α, φ, θ, d}; α is circular.");
    declare_ports(c, true);
    c.cacheable();  // costly enough that sweeps should not recompute it
    c.param_int("pairs", 10000, "random point pairs per segment (thesis §5.3.4)").min(1);
    c.param_int("angle_bins", 5, "bins for each of α, φ and θ (thesis §5.3.4: 5; the experiments use 3, 4, 5)")
        .range(1, 64);
    c.param_int("distance_bins", 5,
                "bins for the normalised distance d (thesis §5.3.4: 5; the experiments use 3, 4, 5)")
        .range(1, 64);
    c.param_int("seed", 0, "seed of the pair sampling; each (sample, segment) derives its own stream from it").min(0);
    declare_normal_radius(c);
    declare_spreading(c);
  }

  void configure(const Params& p) override {
    pairs_ = p.integer("pairs");
    angle_bins_ = static_cast<int>(p.integer("angle_bins"));
    distance_bins_ = static_cast<int>(p.integer("distance_bins"));
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
    normal_radius_ = p.number("normal_radius");
    configure_spreading(p);
  }

  Histogram compute(const SegmentView& s) const override {
    const int A = angle_bins_, D = distance_bins_;
    Histogram h;
    h.feature = "sprh";
    h.layout = {A, A, A, D};
    h.bins = Eigen::VectorXf::Zero(A * A * A * D);
    Scratch& scratch = Scratch::for_this_thread();
    const Surflets surflets(s, normal_radius_, scratch.surflets);
    const auto n = static_cast<std::uint32_t>(surflets.size());
    if (n < 2) {
      normalise_l1(h.bins);
      return h;
    }
    // The pairs, then their relations in vectorised batches; the object size is the larger of
    // the sweep bound and every sampled distance, so the pairs are binned once it is known.
    const std::size_t P = static_cast<std::size_t>(pairs_);
    if (scratch.pairs.size() < 2 * P) scratch.pairs.resize(2 * P);
    std::uint32_t *first = scratch.pairs.data(), *second = first + P;
    Rng rng = Rng::derive(seed_, s.sample_index, s.segment_index);
    sample_surflet_pairs(rng, n, P, first, second);
    if (scratch.relations.size() < 4 * P) scratch.relations.resize(4 * P), scratch.ok.resize(P);
    float* r = scratch.relations.data();
    const SurfletRelations rel{r, r + P, r + 2 * P, r + 3 * P, scratch.ok.data()};
    SurfletPairBatch* batch = &scratch.batch;
    constexpr std::size_t kBatch = SurfletPairBatch::kSize;
    for (std::size_t b = 0; b < P; b += kBatch) {
      const std::size_t count = std::min(kBatch, P - b);
      surflets.gather(first + b, count, batch->p1x, batch->p1y, batch->p1z, batch->n1x, batch->n1y, batch->n1z);
      surflets.gather(second + b, count, batch->p2x, batch->p2y, batch->p2z, batch->n2x, batch->n2y, batch->n2z);
      relate_surflet_pairs(*batch, count, rel.at(b));
    }
    float size = object_size(surflets.x(), surflets.y(), surflets.z(), surflets.size());
    size = std::max(size, largest(rel.distance, P));  // every sampled pair's distance
    if (!(size > 0.0f)) {
      normalise_l1(h.bins);
      return h;
    }
    // The pairs that have a relation, binned in order. Every pair's row is written, the next
    // one over it unless the pair has a relation: no branch to mispredict on the few without.
    // A row is (α + π, cos φ + 1, cos θ + 1, d + 0) times the bins per unit of each, one vector
    // operation each (d ≥ 0, so d + 0 is d).
    HistogramSpreading::Positions pos(static_cast<Eigen::Index>(kBatch), 4);
    const BinGrid grid{h.layout, {true, false, false, false}};
    const float alpha_scale = static_cast<float>(A) / (2.0f * kPi), cos_scale = 0.5f * static_cast<float>(A),
                d_scale = static_cast<float>(D) / size;
    const kernels::Float4 offset = {kPi, 1.0f, 1.0f, 0.0f}, scale = {alpha_scale, cos_scale, cos_scale, d_scale};
    for (std::size_t b = 0; b < P; b += kBatch) {
      const std::size_t end = std::min(P, b + kBatch);
      Eigen::Index rows = 0;
      for (std::size_t k = b; k < end; ++k) {
        const kernels::Float4 r = {rel.alpha[k], rel.cos_phi[k], rel.cos_theta[k], rel.distance[k]};
        kernels::store4(pos.data() + 4 * rows, (r + offset) * scale);
        rows += rel.ok[k];
      }
      if (rows > 0) spreading().accumulate(grid, pos.topRows(rows), Eigen::VectorXf(), h.bins);
    }
    normalise_l1(h.bins);
    return h;
  }

 private:
  // What compute() needs per segment, kept per thread: a segment's arrays are a few hundred KB,
  // which fresh from the allocator (mmap) would cost more in page faults than the feature.
  struct Scratch {
    std::vector<float> surflets, relations;
    std::vector<std::uint32_t> pairs;
    std::vector<std::int32_t> ok;
    SurfletPairBatch batch;
    static Scratch& for_this_thread() {
      thread_local Scratch s;
      return s;
    }
  };

  long long pairs_ = 10000;
  int angle_bins_ = 5, distance_bins_ = 5;
  std::uint64_t seed_ = 0;
  double normal_radius_ = 0.02;
};

}  // namespace

void register_sprh(Registry& r) { r.node<Sprh>("features.sprh"); }

}  // namespace homesight::features
