#include "algorithms/integral_normals.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "homesight/kernels/simd.h"
#include "kernels/normal_rows.h"

namespace homesight::seg {

using kernels::Int4;
using kernels::select;
using kernels::transpose;

IntegralNormals& IntegralNormals::for_this_thread() {
  thread_local IntegralNormals n;
  return n;
}

// Row q's points as separate arrays, padded by one unusable point on each side, in slot q mod 3
// (only the columns the scan reads, [g_lo_, g_hi_); the others are not read):
// a difference row reads rows r − 1, r and r + 1, and each row is gathered once for the three
// (within one scan: scan_rows empties the slots first). An unusable point is gathered as 0 with
// a usable factor of 0, so its masked differences stay finite.
const IntegralNormals::GatheredRow& IntegralNormals::gathered(const CloudView& view, int q) {
  GatheredRow& g = rows_[q % 3];
  if (g.row == q) return g;
  const std::size_t W = std::size_t(view.width);
  g.row = q;
  for (std::vector<float>* a : {&g.x, &g.y, &g.z, &g.usable}) {
    a->resize(W + 2);
    a->front() = a->back() = 0.f;  // the padding; the scan's pixels are written below
  }
  if (prepare_ && q >= ready_rows_) ready_rows_ = prepare_(prepare_fn_, q + 1);
  const pcl::PointXYZRGBA* P = view.points + std::size_t(q) * W;
  const std::uint8_t* U = usable_ ? usable_ + std::size_t(q) * W : nullptr;
  // Loaded whatever the mask (an unusable point's values are not kept), so that the selects
  // need no branch.
  const std::size_t lo = std::size_t(g_lo_), n = std::size_t(g_hi_ - g_lo_);
  float *gx = g.x.data() + lo + 1, *gy = g.y.data() + lo + 1, *gz = g.z.data() + lo + 1, *gu = g.usable.data() + lo + 1;
  gather_row(n, P + lo, U ? U + lo : nullptr, gx, gy, gz, gu);
  return g;
}

// normal_of four pixels at a time (the tail one by one): the windows are transposed into one
// vector per component, then every operation is the scalar one, lane by lane.
void IntegralNormals::row_normals(const NormalRow& row, const pcl::PointXYZRGBA* points, int n, const int* cols,
                                  float* nx, float* ny, float* nz, std::uint8_t* ok) {
  const NormalWindow *prefix = row.prefix(), *carry = row.carry();
  const int k = row.k();
  const Float4 one = {1.f, 1.f, 1.f, 1.f}, half = {0.5f, 0.5f, 0.5f, 0.5f}, zero = {0.f, 0.f, 0.f, 0.f};
  const float big = std::numeric_limits<float>::max();
  const Float4 max = {big, big, big, big};
  int u = 0;
  for (; u + 4 <= n; u += 4) {
    Float4 h[4], v[4], p[4];
    for (int j = 0; j < 4; ++j) {
      const int c = cols[u + j];
      h[j] = (carry[c].h - prefix[c].h) + prefix[c + k].h, v[j] = (carry[c].v - prefix[c].v) + prefix[c + k].v;
      std::memcpy(&p[j], &points[c].x, sizeof(Float4));  // x, y, z and the padding
    }
    Float4 hx, hy, hz, hn, vx, vy, vz, vn, px, py, pz, pw;
    transpose(h[0], h[1], h[2], h[3], hx, hy, hz, hn);
    transpose(v[0], v[1], v[2], v[3], vx, vy, vz, vn);
    transpose(p[0], p[1], p[2], p[3], px, py, pz, pw);
    const Float4 cx = vy * hz - vz * hy, cy = vz * hx - vx * hz, cz = vx * hy - vy * hx;  // v × h
    const Float4 squares = cx * cx + cy * cy + cz * cz;
    Float4 len;
    for (int j = 0; j < 4; ++j) len[j] = std::sqrt(squares[j]);
    const Int4 good = (hn >= half) & (vn >= half) & (len > zero) & (len <= max);
    const Float4 inv = one / select(good, len, one);
    const Float4 x = cx * inv, y = cy * inv, z = cz * inv;
    const Float4 towards = select(x * px + y * py + z * pz > zero, -one, one);
    const Float4 ox = x * towards, oy = y * towards, oz = z * towards;
    std::memcpy(nx + u, &ox, sizeof ox), std::memcpy(ny + u, &oy, sizeof oy), std::memcpy(nz + u, &oz, sizeof oz);
    for (int j = 0; j < 4; ++j) ok[u + j] = std::uint8_t(good[j] & 1);
  }
  for (; u < n; ++u) {
    bool good;
    normal_of(row.at(cols[u]), points[cols[u]], nx[u], ny[u], nz[u], good);
    ok[u] = good;
  }
}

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
  const int lo = c_lo_, hi = c_hi_;  // the scan's columns
  if (columns && leaving)
    for (int u = lo; u < hi; ++u) subtract(columns[u], out[u]);
  // The depth-change threshold, PCL's: |Δz| > 2 · factor · (z + 1) per pixel step, over two steps.
  const GatheredRows rows{c.x.data() + lo, c.y.data() + lo, c.z.data() + lo, c.usable.data() + lo,
                          a.x.data() + lo, a.y.data() + lo, a.z.data() + lo, a.usable.data() + lo,
                          b.x.data() + lo, b.y.data() + lo, b.z.data() + lo, b.usable.data() + lo};
  masked_differences(std::size_t(hi - lo), 2.f * factor_, vertical ? 1.f : 0.f, rows,
                     reinterpret_cast<float*>(out + lo));  // eight floats a pixel: h (Δx, Δy, Δz, n), v (likewise)
  if (columns)
    for (int u = lo; u < hi; ++u) add(columns[u], out[u]);
}

// The current row's prefix sums over padded columns [j_begin, j_end) (block-aligned), restarting
// at every block of 2^shift, and the carries: a block's total at the k positions whose window
// ends in the next block (the other carries stay zero).
void IntegralNormals::window_sums(int j_begin, int j_end, int k, int shift) {
  const int B = 1 << shift;
  for (int bs = j_begin; bs < j_end; bs += B) {
    const int be = std::min(bs + B, j_end);
    NormalWindow w{};
    for (int j = bs; j < be; ++j) {
      prefix_[std::size_t(j)] = w;
      add(w, columns_[std::size_t(j)]);
    }
    if (be == bs + B)
      for (int j = std::max(bs, be - k); j < be; ++j) carry_[std::size_t(j)] = w;
  }
  prefix_[std::size_t(j_end)] = NormalWindow{};  // the start of the next block (j_end is a boundary or W + k)
}

bool IntegralNormals::scan_rows(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s,
                                int row_begin, int row_end, int col_begin, int col_end, RowCallback cb, void* fn,
                                PrepareCallback prepare, void* prepare_fn) {
  if (!can_scan(view)) return false;
  const int W = view.width, H = view.height;
  const int k = std::max(1, int(s.smoothing));
  const int h0 = k / 2, h1 = k - 1 - h0;  // window [x − h0, x + h1], as cv::boxFilter's centred anchor
  const int out_begin = std::clamp(row_begin, 0, H);
  const int out_end = row_end < 0 ? H : std::clamp(row_end, out_begin, H);
  const int c_begin = std::clamp(col_begin, 0, W);
  const int c_end = col_end < 0 ? W : std::clamp(col_end, c_begin, W);
  if (out_begin == out_end || c_begin == c_end) return true;
  factor_ = float(s.depth_change_factor);
  // Blocks of the prefix sums: at least 32 padded columns, and at least a window.
  int shift = 5;
  while ((1 << shift) < k) ++shift;
  // Padded columns the windows of [c_begin, c_end) span, widened to whole blocks; the image columns
  // whose column sums they hold, and the points those read.
  const int j_begin = (c_begin >> shift) << shift;
  const int j_end = std::min(W + k, (((c_end + k - 1) >> shift) + 1) << shift);
  c_lo_ = std::max(0, j_begin - h0), c_hi_ = std::min(W, j_end - h0);
  g_lo_ = std::max(0, c_lo_ - 1), g_hi_ = std::min(W, c_hi_ + 1);
  // Running sums start at the restart row at or before the first output row.
  const int first = out_begin - out_begin % kRestartRows;
  usable_ = usable;  // with finiteness, checked as rows are gathered
  prepare_ = prepare, prepare_fn_ = prepare_fn, ready_rows_ = 0;
  for (GatheredRow& g : rows_) g.row = -1;

  ring_.resize(std::size_t(k) * W);
  columns_.assign(std::size_t(W + k), NormalWindow{});
  prefix_.resize(std::size_t(W + k + 1));
  carry_.assign(std::size_t(W + k), NormalWindow{});
  NormalWindow* col = columns_.data() + h0;  // col[c] for c in [−h0, W + h1): zero outside the image
  auto slot = [&](int r) { return ring_.data() + std::size_t(r % k) * W; };

  for (int v = first; v < out_end; ++v) {
    const int r_new = v + h1;
    if (v == first || v % kRestartRows == 0) {
      // Fresh column sums from the ring, rows in ascending order.
      for (int r = std::max(0, v - h0); r <= std::min(H - 1, r_new); ++r)
        if (v == first || r == r_new) difference_row(view, r, slot(r), nullptr, false);
      std::fill(columns_.begin(), columns_.end(), NormalWindow{});
      for (int r = std::max(0, v - h0); r <= std::min(H - 1, r_new); ++r) {
        const NormalWindow* d = slot(r);
        for (int u = c_lo_; u < c_hi_; ++u) add(col[u], d[u]);
      }
    } else {
      const int r_old = v - 1 - h0;  // leaves the window; r_new (same slot) enters
      if (r_new < H) {
        difference_row(view, r_new, slot(r_new), col, r_old >= 0);
      } else if (r_old >= 0) {
        const NormalWindow* d = slot(r_old);
        for (int u = c_lo_; u < c_hi_; ++u) subtract(col[u], d[u]);
      }
    }
    if (v < out_begin) continue;
    window_sums(j_begin, j_end, k, shift);
    // Every pixel whose window lies in [j_begin, j_end).
    cb(fn, v, NormalRow(prefix_.data(), carry_.data(), k, j_begin, std::min(W, j_end - k + 1)));
  }
  prepare_ = nullptr;  // the producer lives no longer than the scan
  return true;
}

}  // namespace homesight::seg
