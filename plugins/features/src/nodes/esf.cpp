// features.esf: the ensemble of shape functions, for comparison with the thesis' features.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "algorithms/rng.h"
#include "homesight/registry.h"
#include "nodes/feature_node.h"

namespace homesight::features {
namespace {

constexpr int kGrid = 64, kHalf = kGrid / 2, kBins = 64;
constexpr float kHalfPi = 1.57079632679489661923f;

// A 64³ occupancy grid of the object scaled into a sphere of radius 32 voxels, each point
// marking its voxel and the 26 around it (as PCL's ESFEstimation does).
class VoxelGrid {
 public:
  VoxelGrid() : cells_(static_cast<std::size_t>(kGrid) * kGrid * kGrid, 0) {}
  static int coord(float v) {  // PCL's voxel coordinate, clamped into the grid
    const int c = v < 0.0f ? static_cast<int>(std::floor(v)) + kHalf : static_cast<int>(std::ceil(v)) + kHalf - 1;
    return std::clamp(c, 0, kGrid - 1);
  }
  void mark(const Eigen::Vector3f& p) {
    const int x = coord(p.x()), y = coord(p.y()), z = coord(p.z());
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if (inside(x + dx) && inside(y + dy) && inside(z + dz)) cells_[index(x + dx, y + dy, z + dz)] = 1;
  }
  bool occupied(int x, int y, int z) const { return cells_[index(x, y, z)] != 0; }

 private:
  static bool inside(int c) { return c >= 0 && c < kGrid; }
  static std::size_t index(int x, int y, int z) {
    return (static_cast<std::size_t>(x) * kGrid + static_cast<std::size_t>(y)) * kGrid + static_cast<std::size_t>(z);
  }
  std::vector<std::uint8_t> cells_;
};

// Where the line between two points runs: through occupied voxels (in), free ones (out) or both.
struct LineTrace {
  int kind = 0;        // 0 in, 1 out, 2 mixed
  float ratio = 0.0f;  // occupied share of a mixed line
  int occupied = 0;    // occupied voxels on the line
  int voxels = 0;      // voxels on the line
};

// 3-D Bresenham walk between the voxels of two points, classified as in PCL's ESFEstimation::lci.
LineTrace trace(const VoxelGrid& grid, const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  std::array<int, 3> v{VoxelGrid::coord(a.x()), VoxelGrid::coord(a.y()), VoxelGrid::coord(a.z())};
  const std::array<int, 3> t{VoxelGrid::coord(b.x()), VoxelGrid::coord(b.y()), VoxelGrid::coord(b.z())};
  std::array<int, 3> step{}, len{};
  for (int k = 0; k < 3; ++k) {
    step[k] = t[k] - v[k] < 0 ? -1 : 1;
    len[k] = std::abs(t[k] - v[k]);
  }
  // The driving axis is the longest; the two others follow by error accumulation.
  const int major = (len[0] >= len[1] && len[0] >= len[2]) ? 0 : (len[1] >= len[2] ? 1 : 2);
  const int m1 = major == 0 ? 1 : 0, m2 = major == 2 ? 1 : 2;
  const int l = len[major];
  int e1 = 2 * len[m1] - l, e2 = 2 * len[m2] - l;
  LineTrace r;
  for (int i = 1; i < l; ++i) {
    ++r.voxels;
    r.occupied += grid.occupied(v[0], v[1], v[2]);
    if (e1 > 0) v[m1] += step[m1], e1 -= 2 * l;
    if (e2 > 0) v[m2] += step[m2], e2 -= 2 * l;
    e1 += 2 * len[m1];
    e2 += 2 * len[m2];
    v[major] += step[major];
  }
  ++r.voxels;
  r.occupied += grid.occupied(v[0], v[1], v[2]);
  if (r.occupied >= r.voxels - 1)
    r.kind = 0;
  else if (r.occupied <= 7)
    r.kind = 1;
  else
    r.kind = 2, r.ratio = static_cast<float>(r.occupied) / static_cast<float>(r.voxels);
  return r;
}

inline int bin_round(float x) { return std::clamp(static_cast<int>(std::lround(x * (kBins - 1))), 0, kBins - 1); }

// Ensemble of shape functions (Wohlkinger & Vincze 2011), following PCL 1.13's ESFEstimation:
// the object is scaled into a 64³ voxel grid; `samples` random point triples each give three
// D2 distances (classified by the voxels their line crosses: in / out / mixed, plus the
// occupied ratio of mixed lines), three A3 angles and one D3 area (√ of Heron's area), giving
// ten 64-bin histograms, weighted and concatenated as PCL does. Unlike PCL (which seeds rand()
// with the time and can loop forever on flat or tiny objects), triples come from the node's
// seeded generator and attempts are bounded.
class Esf : public FeatureNode {
 public:
  Esf() : FeatureNode(false) {}

  static void declare(Contract& c) {
    c.doc(
        "Ensemble of shape functions (Wohlkinger & Vincze 2011, after PCL's pcl::ESFEstimation but seeded): a "
        "global shape descriptor PCL users reach for, for comparison with SPRH (thesis §3.3.7). Layout {10, 64}: "
        "A3 in/out/mixed, D3 in/out/mixed, D2 in/out/mixed, D2 mixed ratio. No spreading.");
    declare_ports(c, false);
    c.cacheable();  // costly enough that sweeps should not recompute it
    c.param_int("samples", 20000, "random point triples per segment (PCL's value)").min(1);
    c.param_int("seed", 0, "seed of the triple sampling; each (sample, segment) derives its own stream from it").min(0);
  }

  void configure(const Params& p) override {
    samples_ = p.integer("samples");
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
  }

  Histogram compute(const SegmentView& s) const override {
    Histogram h;
    h.feature = "esf";
    h.layout = {10, kBins};
    h.bins = Eigen::VectorXf::Zero(10 * kBins);
    const auto n = static_cast<std::uint32_t>(s.points.size());
    if (n >= 3) compute_into(s, h.bins);
    normalise_l1(h.bins);
    return h;
  }

 private:
  void compute_into(const SegmentView& s, Eigen::VectorXf& out) const {
    const auto& cloud = *s.frame.cloud;
    const auto n = static_cast<std::uint32_t>(s.points.size());
    Eigen::Matrix3Xf p(3, n);
    for (std::uint32_t i = 0; i < n; ++i) p.col(i) = cloud[static_cast<std::size_t>(s.points[i])].getVector3fMap();
    const Eigen::Vector3f centroid = p.rowwise().mean();
    p.colwise() -= centroid;
    const float radius = p.colwise().norm().maxCoeff();
    if (!(radius > 0.0f)) return;
    p *= static_cast<float>(kHalf) / radius;
    VoxelGrid grid;
    for (std::uint32_t i = 0; i < n; ++i) grid.mark(p.col(i));

    enum { A3_IN, A3_OUT, A3_MIX, D3_IN, D3_OUT, D3_MIX, D2_IN, D2_OUT, D2_MIX, D2_RATIO };
    std::array<std::array<float, kBins>, 10> hist{};
    std::vector<float> d2, d3, d3_weight;
    std::vector<int> d2_kind;
    d2.reserve(static_cast<std::size_t>(samples_) * 3);
    d2_kind.reserve(static_cast<std::size_t>(samples_) * 3);
    d3.reserve(static_cast<std::size_t>(samples_));
    d3_weight.reserve(static_cast<std::size_t>(samples_));

    Rng rng = Rng::derive(seed_, s.sample_index, s.segment_index);
    const long long max_attempts = 20 * samples_;
    long long kept = 0;
    for (long long attempt = 0; attempt < max_attempts && kept < samples_; ++attempt) {
      const std::uint32_t i1 = rng.below(n), i2 = rng.below(n), i3 = rng.below(n);
      if (i1 == i2 || i1 == i3 || i2 == i3) continue;
      const Eigen::Vector3f p1 = p.col(i1), p2 = p.col(i2), p3 = p.col(i3);
      Eigen::Vector3f v21 = p2 - p1, v31 = p3 - p1, v23 = p2 - p3;
      const float a = v21.norm(), b = v31.norm(), c = v23.norm(), hs = (a + b + c) * 0.5f;
      const float area2 = hs * (hs - a) * (hs - b) * (hs - c);  // Heron: area²
      if (area2 <= 0.001f) continue;
      v21 /= a, v31 /= b, v23 /= c;
      auto angle_bin = [](float cosine) { return bin_round(std::acos(std::min(1.0f, std::abs(cosine))) / kHalfPi); };
      const int th1 = angle_bin(v21.dot(v31)), th2 = angle_bin(v23.dot(v31)), th3 = angle_bin(v23.dot(v21));
      const LineTrace l12 = trace(grid, p1, p2), l13 = trace(grid, p1, p3), l23 = trace(grid, p2, p3);
      for (const LineTrace* l : {&l12, &l13, &l23}) {
        d2_kind.push_back(l->kind);
        if (l->kind == 2) hist[D2_RATIO][static_cast<std::size_t>(bin_round(l->ratio))] += 1.0f;
      }
      d2.push_back(a), d2.push_back(b), d2.push_back(c);
      d3.push_back(std::sqrt(std::sqrt(area2)));
      const int occupied = l12.occupied + l13.occupied + l23.occupied;
      const int voxels = l12.voxels + l13.voxels + l23.voxels;
      // Each angle is weighted by the length (in voxels) of the side opposite it.
      auto add_a3 = [&](int which) {
        hist[static_cast<std::size_t>(which)][static_cast<std::size_t>(th1)] += static_cast<float>(l23.voxels) / 32.0f;
        hist[static_cast<std::size_t>(which)][static_cast<std::size_t>(th2)] += static_cast<float>(l12.voxels) / 32.0f;
        hist[static_cast<std::size_t>(which)][static_cast<std::size_t>(th3)] += static_cast<float>(l13.voxels) / 32.0f;
      };
      if (occupied <= 21) {
        add_a3(A3_OUT);
        d3_weight.push_back(0.0f);
      } else if (voxels - occupied < 4) {
        add_a3(A3_IN);
        d3_weight.push_back(1.0f);
      } else {
        add_a3(A3_MIX);
        d3_weight.push_back(static_cast<float>(occupied) / static_cast<float>(voxels));
      }
      ++kept;
    }
    if (kept == 0) return;
    const float max_d2 = *std::max_element(d2.begin(), d2.end());
    const float max_d3 = *std::max_element(d3.begin(), d3.end());
    for (std::size_t k = 0; k < d3.size(); ++k) {
      const int which = d3_weight[k] >= 0.999f ? D3_IN : (d3_weight[k] <= 0.001f ? D3_OUT : D3_MIX);
      if (max_d3 > 0)
        hist[static_cast<std::size_t>(which)][static_cast<std::size_t>(bin_round(d3[k] / max_d3))] += 1.0f;
    }
    for (std::size_t k = 0; k < d2.size(); ++k)
      if (max_d2 > 0)
        hist[static_cast<std::size_t>(D2_IN + d2_kind[k])][static_cast<std::size_t>(bin_round(d2[k] / max_d2))] += 1.0f;
    // PCL's weights per histogram (D2 in and the ratio are halved once more).
    const std::array<float, 10> weight{0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 1.0f, 0.5f, 2.0f, 2.0f, 1.0f};
    for (std::size_t k = 0; k < 10; ++k)
      for (std::size_t b = 0; b < kBins; ++b) out[static_cast<Eigen::Index>(k * kBins + b)] = hist[k][b] * weight[k];
  }

  long long samples_ = 20000;
  std::uint64_t seed_ = 0;
};

}  // namespace

void register_esf(Registry& r) { r.node<Esf>("features.esf"); }

}  // namespace homesight::features
