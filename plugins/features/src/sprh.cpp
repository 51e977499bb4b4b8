// features.sprh: the surflet-pair-relation histogram (Wahl et al. 2003; thesis §3.3.7, §5.3.4).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/feature_node.h"
#include "common/object_size.h"
#include "common/rng.h"
#include "common/surface.h"
#include "common/surflet_pairs.h"
#include "registration.h"

namespace homesight::features {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// A segment's surflets (points and unit normals, as SurfacePoints gives them), one array per
// coordinate.
class Surflets {
 public:
  explicit Surflets(const SurfacePoints& sp) {
    const auto n = static_cast<std::size_t>(sp.size());
    for (auto* a : {&x_, &y_, &z_, &nx_, &ny_, &nz_}) a->resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3f p = sp.point(static_cast<Eigen::Index>(k)), q = sp.normal(static_cast<Eigen::Index>(k));
      x_[k] = p[0], y_[k] = p[1], z_[k] = p[2], nx_[k] = q[0], ny_[k] = q[1], nz_[k] = q[2];
    }
  }
  Eigen::Vector3f point(std::size_t k) const { return Eigen::Vector3f(x_[k], y_[k], z_[k]); }
  // The surflets `index[0 .. count)` into a batch's arrays.
  void gather(const std::uint32_t* index, std::size_t count, float* px, float* py, float* pz, float* nx, float* ny,
              float* nz) const {
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = index[k];
      px[k] = x_[i], py[k] = y_[i], pz[k] = z_[i], nx[k] = nx_[i], ny[k] = ny_[i], nz[k] = nz_[i];
    }
  }

 private:
  std::vector<float> x_, y_, z_, nx_, ny_, nz_;
};

class Sprh : public FeatureNode {
 public:
  Sprh() : FeatureNode(true) {}

  static void declare(Contract& c) {
    c.doc("Surflet-pair-relation histogram (thesis §3.3.7, §5.3.4; Wahl et al. 2003): for random pairs of oriented "
          "points of the segment, the angles α, φ, θ and the distance d between the points (divided by the object's "
          "size) are quantised into angle_bins³ × distance_bins bins. Layout {α, φ, θ, d}; α is circular.");
    declare_ports(c, true);
    c.cacheable();  // costly enough that sweeps should not recompute it
    c.param_int("pairs", 10000, "random point pairs per segment (thesis §5.3.4)").min(1);
    c.param_int("angle_bins", 5, "bins for each of α, φ and θ (thesis §5.3.4: 5; the experiments use 3, 4, 5)")
        .range(1, 64);
    c.param_int("distance_bins", 5, "bins for the normalised distance d (thesis §5.3.4: 5; the experiments use 3, 4, 5)")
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
    const SurfacePoints sp = surface_points(s, normal_radius_);
    const auto n = static_cast<std::uint32_t>(sp.size());
    if (n < 2) {
      normalise_l1(h.bins);
      return h;
    }
    // The surflets side by side: pairs read them at random, and in place a segment's points
    // lie spread over the frame's 10 MB cloud and 5 MB of normals.
    const Surflets surflets(sp);
    // The pairs, drawn once; the object size is the larger of the sweep bound and every
    // sampled distance, so it is known before the first pair is binned.
    const std::size_t P = static_cast<std::size_t>(pairs_);
    std::vector<std::uint32_t> first(P), second(P);
    Rng rng = Rng::derive(seed_, s.sample_index, s.segment_index);
    for (std::size_t k = 0; k < P; ++k) {
      first[k] = rng.below(n);
      second[k] = rng.below(n - 1);
      second[k] += second[k] >= first[k];
    }
    float size = object_size(sp.size(), [&surflets](Eigen::Index k) { return surflets.point(static_cast<std::size_t>(k)); });
    for (std::size_t k = 0; k < P; ++k)
      size = std::max(size, (surflets.point(second[k]) - surflets.point(first[k])).norm());
    if (!(size > 0.0f)) {
      normalise_l1(h.bins);
      return h;
    }
    // Batches of pairs related at once; the pairs that have a relation are binned in order.
    constexpr std::size_t kBatch = SurfletPairBatch::kSize;
    const auto batch = std::make_unique<SurfletPairBatch>();
    const auto rel = std::make_unique<SurfletRelations>();
    HistogramSpreading::Positions pos(static_cast<Eigen::Index>(kBatch), 4);
    const BinGrid grid{h.layout, {true, false, false, false}};
    const float alpha_scale = static_cast<float>(A) / (2.0f * kPi), cos_scale = 0.5f * static_cast<float>(A),
                d_scale = static_cast<float>(D) / size;
    for (std::size_t b = 0; b < P; b += kBatch) {
      const std::size_t count = std::min(kBatch, P - b);
      surflets.gather(first.data() + b, count, batch->p1x, batch->p1y, batch->p1z, batch->n1x, batch->n1y, batch->n1z);
      surflets.gather(second.data() + b, count, batch->p2x, batch->p2y, batch->p2z, batch->n2x, batch->n2y, batch->n2z);
      relate_surflet_pairs(*batch, count, *rel);
      Eigen::Index rows = 0;
      for (std::size_t k = 0; k < count; ++k) {
        if (!rel->ok[k]) continue;
        pos(rows, 0) = (rel->alpha[k] + kPi) * alpha_scale;
        pos(rows, 1) = (rel->cos_phi[k] + 1.0f) * cos_scale;
        pos(rows, 2) = (rel->cos_theta[k] + 1.0f) * cos_scale;
        pos(rows, 3) = rel->distance[k] * d_scale;
        ++rows;
      }
      if (rows > 0) spreading().accumulate(grid, pos.topRows(rows), Eigen::VectorXf(), h.bins);
    }
    normalise_l1(h.bins);
    return h;
  }

 private:
  long long pairs_ = 10000;
  int angle_bins_ = 5, distance_bins_ = 5;
  std::uint64_t seed_ = 0;
  double normal_radius_ = 0.02;
};

}  // namespace

void register_sprh(Registry& r) { r.node<Sprh>("features.sprh"); }

}  // namespace homesight::features
