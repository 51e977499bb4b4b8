#pragma once
// Thesis §3.3.4: integral-image normals by the average 3-D gradient — the normal at a pixel is
// the cross product of the mean vertical and mean horizontal 3-D differences over a
// smoothing × smoothing window, differences being taken between the pixel's neighbours.
//
// Robust to NaN holes: a difference exists only where both neighbours are measured, and each
// window averages the differences that exist (their count travels in a fourth channel), so a
// pixel next to a hole keeps a normal from the valid part of its window. Stock PCL instead
// treats every hole as a depth edge and shrinks the window to the distance from it, which
// leaves the pixels around holes without normals (tests/plugins/segmentation/test_normals.cpp
// compares the two on the real scans). Depth edges (the depth-change factor) are handled by
// dropping the differences that straddle one: |Δz| > 2 · factor · (z + 1) per pixel step, PCL's
// threshold.
//
// The window sums are streamed row by row rather than kept as images: running column sums over
// a ring of difference rows, then prefix sums along the row, from which a pixel's window is a
// subtraction and an addition (NormalRow) — segmentation.geometric reads them once, on the floor
// band, while they are in cache. The running column sums restart every kRestartRows rows and the
// prefix sums every 32 (padded) columns, so a pixel's sums do not depend on which rows and
// columns a scan covers: the composite (the band's rows), segmentation.normals on a frame and
// on the tiles of its candidates all get bit-identical normals.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "algorithms/cloud_view.h"
#include "algorithms/settings.h"
#include "homesight/kernels/simd.h"
#include "kernels/floor_support.h"

namespace homesight::seg {

using kernels::Float4;

// A pixel's window sums: of the horizontal neighbour differences (Δx, Δy, Δz, count) and of the
// vertical ones.
struct NormalWindow {
  Float4 h, v;
};
inline void add(NormalWindow& a, const NormalWindow& b) { a.h += b.h, a.v += b.v; }
inline void subtract(NormalWindow& a, const NormalWindow& b) { a.h -= b.h, a.v -= b.v; }

// One row of window sums, from prefix sums along the row of the column sums (zero-padded: the
// window of pixel u spans padded columns [u, u + k)). The prefix sums restart at every block of
// 2^shift padded columns, so that a pixel's window does not depend on which columns a scan
// covers: window(u) = (carry[u] − prefix[u]) + prefix[u + k], where prefix[j] sums j's block up
// to j, and carry[u] is the total of u's block when the window leaves it (else zero).
class NormalRow {
 public:
  NormalRow(const NormalWindow* prefix, const NormalWindow* carry, int k, int begin, int end)
      : prefix_(prefix), carry_(carry), k_(k), begin_(begin), end_(end) {}
  NormalWindow at(int u) const {
    const NormalWindow& a = prefix_[u + k_];
    const NormalWindow& b = prefix_[u];
    const NormalWindow& c = carry_[u];
    return NormalWindow{(c.h - b.h) + a.h, (c.v - b.v) + a.v};
  }
  const NormalWindow* prefix() const { return prefix_; }
  const NormalWindow* carry() const { return carry_; }
  int k() const { return k_; }
  // The pixels whose windows this row holds: [begin, end).
  int begin() const { return begin_; }
  int end() const { return end_; }

 private:
  const NormalWindow* prefix_;
  const NormalWindow* carry_;
  int k_, begin_, end_;
};

class IntegralNormals {
 public:
  static constexpr int kRestartRows = 32;

  // One estimator per thread, its buffers reused from frame to frame.
  static IntegralNormals& for_this_thread();

  // Whether a scan computes anything for `view`: an organized cloud of at least 3 × 3 points.
  static bool can_scan(const CloudView& view) { return view.organized && view.width >= 3 && view.height >= 3; }

  // Streams the window sums of rows [row_begin, row_end) of the organized `view` (-1: to the
  // last row), in order: row_fn(v, row) with row.at(u) for u in [0, width). `usable` (one byte
  // per pixel, or null for "every finite point") marks the points that take part, e.g. those
  // the distance filter kept. False (no call) when the view is not organized or smaller than 3×3.
  template <class RowFn>
  bool scan(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s, int row_begin, int row_end,
            RowFn&& row_fn) {
    return scan_rows(view, usable, s, row_begin, row_end, 0, -1, &call<RowFn>, &row_fn, nullptr, nullptr);
  }
  // The same, with `usable` written while the scan runs: prepare(n) is called before the scan
  // first reads a point of row n − 1 (rows in ascending order), must make `usable` valid for
  // rows [0, n) at least, and returns how many rows are valid. A producer that computes the
  // mask row by row (segmentation.geometric's distance filter) thus runs just ahead of the scan,
  // which reads the points while they are still in cache.
  template <class PrepareFn, class RowFn>
  bool scan_prepared(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s, int row_begin,
                     int row_end, PrepareFn&& prepare, RowFn&& row_fn) {
    return scan_rows(view, usable, s, row_begin, row_end, 0, -1, &call<RowFn>, &row_fn, &call_prepare<PrepareFn>,
                     &prepare);
  }
  // The same for the pixels of columns [col_begin, col_end) only (-1: to the last column):
  // row.at(u) for u in [row.begin(), row.end()) ⊇ those columns, the values a whole-row scan
  // gives, bit for bit; only the columns their windows reach are computed.
  template <class RowFn>
  bool scan(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s, int row_begin, int row_end,
            int col_begin, int col_end, RowFn&& row_fn) {
    return scan_rows(view, usable, s, row_begin, row_end, col_begin, col_end, &call<RowFn>, &row_fn, nullptr, nullptr);
  }

  // The unit normal of the pixel with these window sums at point p, oriented towards the camera
  // (the origin); `ok` false when the window holds no difference in either direction (n is
  // then meaningless). Without a branch, so that a loop over a row overlaps the square roots
  // and divisions of neighbouring pixels; normal() below is the same arithmetic.
  static void normal_of(const NormalWindow& w, const pcl::PointXYZRGBA& p, float& nx, float& ny, float& nz, bool& ok) {
    const float ax = w.v[0], ay = w.v[1], az = w.v[2], bx = w.h[0], by = w.h[1], bz = w.h[2];
    const float cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;  // a × b
    const float len = std::sqrt(cx * cx + cy * cy + cz * cz);
    ok = (w.h[3] >= 0.5f) & (w.v[3] >= 0.5f) & (len > 0.f) & (len <= std::numeric_limits<float>::max());
    const float inv = 1.f / (ok ? len : 1.f);
    nx = cx * inv, ny = cy * inv, nz = cz * inv;
    const float towards = nx * p.x + ny * p.y + nz * p.z > 0.f ? -1.f : 1.f;  // the viewpoint is the origin
    nx *= towards, ny *= towards, nz *= towards;
  }
  // normal_of for the pixels `columns[0 .. n)` of a row (`points`: the row's), into one array
  // per component and a 0/1 `ok`, entry j for pixel columns[j]: the same arithmetic, four
  // pixels at a time (a square root and a division a pixel are most of the floor band's cost).
  static void row_normals(const NormalRow& row, const pcl::PointXYZRGBA* points, int n, const int* columns, float* nx,
                          float* ny, float* nz, std::uint8_t* ok);
  // The same, as a vector: false (and NaN) without a normal.
  static bool normal(const NormalWindow& w, const pcl::PointXYZRGBA& p, Eigen::Vector3f& n) {
    bool ok;
    normal_of(w, p, n[0], n[1], n[2], ok);
    if (!ok) n.setConstant(std::numeric_limits<float>::quiet_NaN());
    return ok;
  }

 private:
  using RowCallback = void (*)(void* fn, int v, const NormalRow& row);
  template <class RowFn>
  static void call(void* fn, int v, const NormalRow& row) {
    (*static_cast<std::remove_reference_t<RowFn>*>(fn))(v, row);
  }
  using PrepareCallback = int (*)(void* fn, int rows);
  template <class PrepareFn>
  static int call_prepare(void* fn, int rows) {
    return (*static_cast<std::remove_reference_t<PrepareFn>*>(fn))(rows);
  }
  bool scan_rows(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s, int row_begin, int row_end,
                 int col_begin, int col_end, RowCallback cb, void* fn, PrepareCallback prepare, void* prepare_fn);
  struct GatheredRow {
    int row = -1;
    std::vector<float> x, y, z, usable;  // usable: 1 or 0, a factor in the vectorised loop
  };
  const GatheredRow& gathered(const CloudView& view, int q);
  void difference_row(const CloudView& view, int r, NormalWindow* out, NormalWindow* columns, bool leaving);
  void window_sums(int j_begin, int j_end, int k, int shift);

  const std::uint8_t* usable_ = nullptr;  // the scan's `usable` (null: every finite point)
  PrepareCallback prepare_ = nullptr;     // scan_prepared's producer of `usable`
  void* prepare_fn_ = nullptr;
  int ready_rows_ = 0;                 // rows of `usable` valid so far
  std::vector<NormalWindow> ring_;     // the last k difference rows, row r in slot r mod k
  std::vector<NormalWindow> columns_;  // column sums of the current row, with k zero columns of padding
  std::vector<NormalWindow> prefix_;   // the current row's prefix sums of columns_, per block
  std::vector<NormalWindow> carry_;    // block totals where a window leaves its block, else zero
  int c_lo_ = 0, c_hi_ = 0;            // the image columns whose column sums a scan keeps
  int g_lo_ = 0, g_hi_ = 0;            // and the columns of points they read
  GatheredRow rows_[3];
  float factor_ = 0.02f;
};

// One row's listed pixels and their normals (IntegralNormals::row_normals), with buffers for a
// row of `width` kept across the rows of a scan.
class RowNormals {
 public:
  explicit RowNormals(int width)
      : columns_(std::size_t(std::max(0, width)) + 1),
        nx_(columns_.size()),
        ny_(columns_.size()),
        nz_(columns_.size()),
        ok_(columns_.size()) {}
  // Lists the pixels u in [begin, end) for which keep(u), without a branch per pixel (every u is
  // written, the next one over it unless kept: the spare slot takes the last).
  template <class Keep>
  int list(int begin, int end, Keep keep) {
    int n = 0;
    int* c = columns_.data();
    for (int u = begin; u < end; ++u) c[n] = u, n += bool(keep(u));
    return size_ = n;
  }
  // The listed pixels' normals; `points` is the row's.
  void compute(const NormalRow& row, const pcl::PointXYZRGBA* points) {
    IntegralNormals::row_normals(row, points, size_, columns_.data(), nx_.data(), ny_.data(), nz_.data(), ok_.data());
  }
  int size() const { return size_; }
  // Entry j: pixel column(j) of the row, its normal when ok(j).
  int column(int j) const { return columns_[std::size_t(j)]; }
  bool ok(int j) const { return ok_[std::size_t(j)] != 0; }
  float nx(int j) const { return nx_[std::size_t(j)]; }
  float ny(int j) const { return ny_[std::size_t(j)]; }
  float nz(int j) const { return nz_[std::size_t(j)]; }
  // The listed pixels with their normals, for the floor support kernel.
  BandNormals band() const {
    return BandNormals{columns_.data(), nx_.data(), ny_.data(), nz_.data(), ok_.data(), std::size_t(size_)};
  }

 private:
  std::vector<int> columns_;
  std::vector<float> nx_, ny_, nz_;
  std::vector<std::uint8_t> ok_;
  int size_ = 0;
};

}  // namespace homesight::seg
