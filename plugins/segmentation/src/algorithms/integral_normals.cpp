#include "algorithms/integral_normals.h"

#include <algorithm>
#include <cmath>

namespace homesight::seg {


IntegralNormals& IntegralNormals::for_this_thread() {
  thread_local IntegralNormals n;
  return n;
}

// Row q's points as separate arrays, padded by one unusable point on each side, in slot q mod 3:
// a difference row reads rows r − 1, r and r + 1, and each row is gathered once for the three
// (within one scan: scan_rows empties the slots first). Only the scan's columns and their
// neighbours are gathered. An unusable point (not marked usable, or not finite) is gathered as
// 0 with a usable factor of 0, so its masked differences stay finite.
const IntegralNormals::GatheredRow& IntegralNormals::gathered(const CloudView& view, int q) {
  GatheredRow& g = rows_[q % 3];
  if (g.row == q) return g;
  const std::size_t W = std::size_t(view.width);
  g.row = q;
  for (std::vector<float>* a : {&g.x, &g.y, &g.z, &g.usable}) {
    a->resize(W + 2);
    a->front() = a->back() = 0.f;  // the padding
  }
  const std::size_t row = std::size_t(q) * W;
  const pcl::PointXYZRGBA* P = view.points + row;
  const std::uint8_t* U = usable_mask_ ? usable_mask_ + row : nullptr;
  const std::size_t lo = std::size_t(std::max(0, c0_ - 1)), hi = std::min(W, std::size_t(c1_) + 1);
  for (std::size_t u = lo; u < hi; ++u) {
    const float x = P[u].x, y = P[u].y, z = P[u].z;
    const bool ok = (!U || U[u] != 0) & (x * 0.f == 0.f) & (y * 0.f == 0.f) & (z * 0.f == 0.f);  // finite
    g.x[u + 1] = ok ? x : 0.f, g.y[u + 1] = ok ? y : 0.f, g.z[u + 1] = ok ? z : 0.f;
    g.usable[u + 1] = ok ? 1.f : 0.f;
  }
  return g;
}

namespace {

// The masked differences of one row over gathered (padded) rows c (this row), a (above) and b
// (below): eight floats a pixel into o. A function of its own, with restrict parameters, so
// that GCC vectorises it.
void masked_differences(std::size_t W, float edge, float vertical_mask, const float* __restrict cx,
                        const float* __restrict cy, const float* __restrict cz, const float* __restrict cu,
                        const float* __restrict ax, const float* __restrict ay, const float* __restrict az,
                        const float* __restrict au, const float* __restrict bx, const float* __restrict by,
                        const float* __restrict bz, const float* __restrict bu, float* __restrict o) {
  // Padded rows: pixel u is at u + 1, its left neighbour at u, its right one at u + 2.
  for (std::size_t u = 0; u < W; ++u) {
    const float zl = cz[u], zr = cz[u + 2], za = az[u + 1], zb = bz[u + 1];
    // The padding's usable factor is 0: no horizontal difference at the image's sides.
    const float mh = cu[u] * cu[u + 2] * float(std::fabs(zl - zr) <= edge * (std::fabs(zl) + 1.f) * 2.f);
    const float mv = vertical_mask * au[u + 1] * bu[u + 1] * float(std::fabs(za - zb) <= edge * (std::fabs(za) + 1.f) * 2.f);
    float* d = o + 8 * u;
    d[0] = (cx[u + 2] - cx[u]) * mh, d[1] = (cy[u + 2] - cy[u]) * mh, d[2] = (zr - zl) * mh, d[3] = mh;
    d[4] = (bx[u + 1] - ax[u + 1]) * mv, d[5] = (by[u + 1] - ay[u + 1]) * mv, d[6] = (zb - za) * mv, d[7] = mv;
  }
}

}  // namespace

// Row r's neighbour differences: horizontal between u − 1 and u + 1, vertical between r − 1 and
// r + 1, each (Δx, Δy, Δz, 1) where both neighbours are usable and no depth edge lies between
// them, else zero (as outside the image). With `columns`, the row also enters the column sums,
// the ring row it replaces (`leaving`) leaving them: (sum − old) + new. Masks are 0/1 factors
// over the gathered rows, so the loop vectorises.
void IntegralNormals::difference_row(const CloudView& view, int r, NormalWindow* out, NormalWindow* columns,
                                     bool leaving) {
  const bool vertical = r >= 1 && r + 1 < view.height;
  const GatheredRow& c = gathered(view, r);
  const GatheredRow& a = vertical ? gathered(view, r - 1) : c;  // above and below
  const GatheredRow& b = vertical ? gathered(view, r + 1) : c;
  const std::size_t c0 = std::size_t(c0_), n = std::size_t(c1_ - c0_);  // the scan's columns
  out += c0;
  if (columns) columns += c0;
  if (columns && leaving)
    for (std::size_t u = 0; u < n; ++u) subtract(columns[u], out[u]);
  // The depth-change threshold, PCL's: |Δz| > 2 · factor · (z + 1) per pixel step, over two steps.
  masked_differences(n, 2.f * factor_, vertical ? 1.f : 0.f, c.x.data() + c0, c.y.data() + c0, c.z.data() + c0,
                     c.usable.data() + c0, a.x.data() + c0, a.y.data() + c0, a.z.data() + c0, a.usable.data() + c0,
                     b.x.data() + c0, b.y.data() + c0, b.z.data() + c0, b.usable.data() + c0,
                     reinterpret_cast<float*>(out));  // eight floats a pixel: h (Δx, Δy, Δz, n), v (likewise)
  if (columns)
    for (std::size_t u = 0; u < n; ++u) add(columns[u], out[u]);
}

bool IntegralNormals::scan_rows(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s, int row_begin,
                                int row_end, int col_begin, int col_end, RowCallback cb, void* fn) {
  if (!view.organized || view.width < 3 || view.height < 3) return false;
  const int W = view.width, H = view.height;
  const int k = std::max(1, int(s.smoothing));
  const int h0 = k / 2, h1 = k - 1 - h0;  // window [x − h0, x + h1], as cv::boxFilter's centred anchor
  const int out_begin = std::clamp(row_begin, 0, H);
  const int out_end = row_end < 0 ? H : std::clamp(row_end, out_begin, H);
  const int u_begin = std::clamp(col_begin, 0, W);
  const int u_end = col_end < 0 ? W : std::clamp(col_end, u_begin, W);
  if (out_begin == out_end || u_begin == u_end) return true;
  factor_ = float(s.depth_change_factor);
  usable_mask_ = usable;
  // The columns the windows read, from the start of their first block (running sums along the
  // row begin there).
  const int lo = std::max(0, u_begin - h0);
  c0_ = lo - lo % kRestartColumns, c1_ = std::min(W, u_end + h1);
  // Running column sums start at the restart row at or before the first output row.
  const int first = out_begin - out_begin % kRestartRows;
  for (GatheredRow& g : rows_) g.row = -1;

  ring_.resize(std::size_t(k) * W);
  columns_.resize(std::size_t(W));
  running_.resize(std::size_t(W));
  NormalWindow* col = columns_.data();
  auto slot = [&](int r) { return ring_.data() + std::size_t(r % k) * W; };

  for (int v = first; v < out_end; ++v) {
    const int r_new = v + h1;
    if (v == first || v % kRestartRows == 0) {
      // Fresh column sums from the ring, rows in ascending order.
      for (int r = std::max(0, v - h0); r <= std::min(H - 1, r_new); ++r)
        if (v == first || r == r_new) difference_row(view, r, slot(r), nullptr, false);
      std::fill(col + c0_, col + c1_, NormalWindow{});
      for (int r = std::max(0, v - h0); r <= std::min(H - 1, r_new); ++r) {
        const NormalWindow* d = slot(r);
        for (int u = c0_; u < c1_; ++u) add(col[u], d[u]);
      }
    } else {
      const int r_old = v - 1 - h0;  // leaves the window; r_new (same slot) enters
      if (r_new < H) {
        difference_row(view, r_new, slot(r_new), col, r_old >= 0);
      } else if (r_old >= 0) {
        const NormalWindow* d = slot(r_old);
        for (int u = c0_; u < c1_; ++u) subtract(col[u], d[u]);
      }
    }
    if (v < out_begin) continue;
    // Running sums along the row, block by block: running[j] = Σ columns[block start .. j].
    NormalWindow* q = running_.data();
    for (int b = c0_; b < c1_; b += kRestartColumns) {
      NormalWindow w{};
      for (int j = b, e = std::min(c1_, b + kRestartColumns); j < e; ++j) {
        add(w, col[j]);
        q[j] = w;
      }
    }
    cb(fn, v, NormalRow(q, W, h0, h1));
  }
  return true;
}

}  // namespace homesight::seg
