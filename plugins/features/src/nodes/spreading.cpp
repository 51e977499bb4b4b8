// Histogram spreading schemes (thesis §2.4.2), registered as components of kind "spreading".
#include <array>
#include <cmath>

#include "homesight/components/spreading.h"
#include "homesight/error.h"
#include "homesight/kernels/finite.h"
#include "homesight/registry.h"

namespace homesight::features {
namespace {

constexpr std::size_t kMaxDims = 8;

// Row-major strides of the grid, after checking the call is consistent.
std::array<std::size_t, kMaxDims> strides_of(const BinGrid& grid, Eigen::Index cols, Eigen::Index rows,
                                             Eigen::Index weights, Eigen::Index bins) {
  const std::size_t dims = grid.layout.size();
  if (dims == 0 || dims > kMaxDims)
    throw internal_error("spreading: a histogram grid needs 1 to " + std::to_string(kMaxDims) + " dimensions");
  if (static_cast<std::size_t>(cols) != dims)
    throw internal_error("spreading: positions have " + std::to_string(cols) + " columns for a " +
                         std::to_string(dims) + "-dimensional grid");
  if (weights != 0 && weights != rows)
    throw internal_error("spreading: " + std::to_string(weights) + " weights for " + std::to_string(rows) + " samples");
  std::array<std::size_t, kMaxDims> stride{};
  std::size_t size = 1;
  for (std::size_t d = dims; d-- > 0;) {
    if (grid.layout[d] < 1) throw internal_error("spreading: a grid dimension has no bins");
    stride[d] = size;
    size *= static_cast<std::size_t>(grid.layout[d]);
  }
  if (static_cast<std::size_t>(bins) != size)
    throw internal_error("spreading: " + std::to_string(bins) + " bins for a grid of " + std::to_string(size));
  return stride;
}

// The bin a coordinate falls in; the upper end of the range counts in the last bin, NaN and
// what lies below the range in the first. Clamped with selects, not branches (the per-point loops
// below), then truncated: truncation equals floor for x ≥ 0, and is much cheaper than floorf
// without SSE4.1.
inline int bin_of(float x, int n) {
  const float top = static_cast<float>(n - 1);
  x = x > 0.0f ? x : 0.0f;  // NaN → 0 too: a valid index for a row that is then skipped
  x = x < top ? x : top;
  return static_cast<int>(x);
}
// The same for the four coordinates of a sample at once: lane d is bin_of(x[d], top[d] + 1).
inline kernels::Int4 bin_of(kernels::Float4 x, kernels::Float4 top) {
  const kernels::Float4 zero = {0.0f, 0.0f, 0.0f, 0.0f};
  x = kernels::select(x > zero, x, zero);
  x = kernels::select(x < top, x, top);
  return __builtin_convertvector(x, kernels::Int4);
}

// Each sample adds its weight to the one bin it falls in. The features call this for every
// point or pair (hundreds of thousands a frame), so the common grids of 1 to 4 dimensions have a
// loop of their own, without a branch per coordinate.
class NoSpreading : public HistogramSpreading {
 public:
  void accumulate(const BinGrid& grid, const Eigen::Ref<const Positions>& pos,
                  const Eigen::Ref<const Eigen::VectorXf>& w, Eigen::Ref<Eigen::VectorXf> bins) const override {
    const auto stride = strides_of(grid, pos.cols(), pos.rows(), w.size(), bins.size());
    switch (grid.layout.size()) {
      case 1:
        return accumulate_fixed<1>(grid, stride, pos, w, bins);
      case 2:
        return accumulate_fixed<2>(grid, stride, pos, w, bins);
      case 3:
        return accumulate_fixed<3>(grid, stride, pos, w, bins);
      case 4:
        return accumulate_fixed<4>(grid, stride, pos, w, bins);
      default:
        break;
    }
    const std::size_t dims = grid.layout.size();
    for (Eigen::Index i = 0; i < pos.rows(); ++i) {
      std::size_t idx = 0;
      bool finite = true;
      for (std::size_t d = 0; d < dims; ++d) {
        const float x = pos(i, static_cast<Eigen::Index>(d));
        finite = finite && std::isfinite(x);
        idx += static_cast<std::size_t>(bin_of(x, grid.layout[d])) * stride[d];
      }
      if (finite) bins[static_cast<Eigen::Index>(idx)] += w.size() ? w[i] : 1.0f;
    }
  }

 private:
  template <int Dims>
  static void accumulate_fixed(const BinGrid& grid, const std::array<std::size_t, kMaxDims>& stride,
                               const Eigen::Ref<const Positions>& pos, const Eigen::Ref<const Eigen::VectorXf>& w,
                               Eigen::Ref<Eigen::VectorXf> bins) {
    int n[Dims], step[Dims];
    for (int d = 0; d < Dims; ++d)
      n[d] = grid.layout[static_cast<std::size_t>(d)], step[d] = int(stride[std::size_t(d)]);
    const float* row = pos.data();
    const Eigen::Index row_step = pos.outerStride(), rows = pos.rows();
    const float* weight = w.size() ? w.data() : nullptr;
    float* out = bins.data();
    if constexpr (Dims == 4) {
      // A sample's four coordinates side by side (SPRH's pairs, 10,000 a segment): one vector
      // each for the finite test and the bins.
      if (row_step == 4) {
        const kernels::Float4 top = {float(n[0] - 1), float(n[1] - 1), float(n[2] - 1), float(n[3] - 1)};
        const kernels::Int4 steps = {step[0], step[1], step[2], step[3]};
        for (Eigen::Index i = 0; i < rows; ++i, row += 4) {
          const kernels::Float4 x = kernels::load4(row);
          const kernels::Int4 finite = kernels::finite(x), b = bin_of(x, top) * steps;
          if (finite[0] & finite[1] & finite[2] & finite[3])
            out[b[0] + b[1] + b[2] + b[3]] += weight ? weight[i] : 1.0f;
        }
        return;
      }
    }
    for (Eigen::Index i = 0; i < rows; ++i, row += row_step) {
      int idx = 0;
      bool finite = true;
      for (int d = 0; d < Dims; ++d) {
        finite &= kernels::finite(row[d]);
        idx += bin_of(row[d], n[d]) * step[d];
      }
      if (finite) out[idx] += weight ? weight[i] : 1.0f;
    }
  }
};

// Linear interpolation (thesis §2.4.2): along each dimension a sample at fraction f of its bin
// [b, b+1) adds 1 to bin b, 1 − f to bin b − 1 and f to bin b + 1 (its distance from the edge
// of its bin opposite each neighbour), and the dimensions multiply: 3^dim bins receive a total of
// 2^dim per sample. Example: 1.25 in [0, 3) with width-1 bins adds 0.75, 1, 0.25. A neighbour
// beyond the edge of a circular dimension wraps round; beyond a non-circular edge its share goes
// to the edge bin, so every sample still adds 2^dim.
class LinearSpreading : public HistogramSpreading {
 public:
  void accumulate(const BinGrid& grid, const Eigen::Ref<const Positions>& pos,
                  const Eigen::Ref<const Eigen::VectorXf>& w, Eigen::Ref<Eigen::VectorXf> bins) const override {
    const auto stride = strides_of(grid, pos.cols(), pos.rows(), w.size(), bins.size());
    const std::size_t dims = grid.layout.size();
    std::array<std::array<std::size_t, 3>, kMaxDims> offset{};  // per dimension: bin − 1, bin, bin + 1
    std::array<std::array<float, 3>, kMaxDims> share{};
    for (Eigen::Index i = 0; i < pos.rows(); ++i) {
      bool finite = true;
      for (std::size_t d = 0; d < dims; ++d) {
        const float x = pos(i, static_cast<Eigen::Index>(d));
        if (!std::isfinite(x)) {
          finite = false;
          break;
        }
        const int n = grid.layout[d];
        const int b = bin_of(x, n);
        float f = x - static_cast<float>(b);
        f = f < 0.0f ? 0.0f : (f > 1.0f ? 1.0f : f);
        int lo = b - 1, hi = b + 1;
        if (grid.is_circular(d)) {
          lo = (lo + n) % n;
          hi = hi % n;
        } else {
          lo = lo < 0 ? 0 : lo;
          hi = hi >= n ? n - 1 : hi;
        }
        offset[d] = {static_cast<std::size_t>(lo) * stride[d], static_cast<std::size_t>(b) * stride[d],
                     static_cast<std::size_t>(hi) * stride[d]};
        share[d] = {1.0f - f, 1.0f, f};
      }
      if (!finite) continue;
      const float weight = w.size() ? w[i] : 1.0f;
      // Visit the 3^dims combinations with an odometer over the per-dimension choices.
      std::array<int, kMaxDims> pick{};
      while (true) {
        std::size_t idx = 0;
        float v = weight;
        for (std::size_t d = 0; d < dims; ++d) {
          idx += offset[d][static_cast<std::size_t>(pick[d])];
          v *= share[d][static_cast<std::size_t>(pick[d])];
        }
        bins[static_cast<Eigen::Index>(idx)] += v;
        std::size_t d = 0;
        while (d < dims && ++pick[d] == 3) pick[d++] = 0;
        if (d == dims) break;
      }
    }
  }
};

}  // namespace

void register_spreading(Registry& r) {
  r.component<NoSpreading>("spreading", "none", "each sample adds its weight to the bin it falls in");
  r.component<LinearSpreading>(
      "spreading", "linear",
      "parameter-free linear interpolation (thesis §2.4.2): a sample also adds to the two neighbouring bins along "
      "each dimension, in proportion to its distance from the opposite edge of its bin (2^dim per sample)");
}

}  // namespace homesight::features
