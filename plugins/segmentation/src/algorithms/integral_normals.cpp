#include "algorithms/integral_normals.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace homesight::seg {


IntegralNormals& IntegralNormals::for_this_thread() {
  thread_local IntegralNormals n;
  return n;
}

// Row r's neighbour differences: horizontal between u − 1 and u + 1, vertical between r − 1 and
// r + 1, each (Δx, Δy, Δz, 1) where both neighbours are usable and no depth edge lies between
// them, else zero (as outside the image). With `columns`, the row also enters the column sums
// as it is written, the ring row it replaces (`leaving`) leaving them: (sum − old) + new.
void IntegralNormals::difference_row(const CloudView& view, int r, NormalWindow* out, NormalWindow* columns,
                                     bool leaving) const {
  const int W = view.width, H = view.height;
  const pcl::PointXYZRGBA* P = view.points;
  const std::uint8_t* U = usable_.data();
  const float factor = factor_;
  auto continuous = [factor](float za, float zb) { return std::fabs(za - zb) <= 2.f * factor * (std::fabs(za) + 1.f) * 2.f; };
  const std::size_t row = std::size_t(r) * std::size_t(W);
  const bool vertical = r >= 1 && r + 1 < H;
  // (x, y, z, ·) of a point as one vector; the fourth lane is replaced by the count.
  auto xyz = [P](std::size_t i) {
    Float4 q;
    std::memcpy(&q, P[i].data, sizeof q);
    return q;
  };
  for (int u = 0; u < W; ++u) {
    NormalWindow d{};
    if (u >= 1 && u + 1 < W) {
      const std::size_t l = row + std::size_t(u) - 1, rt = row + std::size_t(u) + 1;
      if (U[l] & U[rt] & continuous(P[l].z, P[rt].z)) d.h = xyz(rt) - xyz(l), d.h[3] = 1.f;
    }
    if (vertical) {
      const std::size_t a = row - std::size_t(W) + std::size_t(u), b = row + std::size_t(W) + std::size_t(u);
      if (U[a] & U[b] & continuous(P[a].z, P[b].z)) d.v = xyz(b) - xyz(a), d.v[3] = 1.f;
    }
    if (columns) {
      if (leaving) subtract(columns[u], out[u]);
      add(columns[u], d);
    }
    out[u] = d;
  }
}

bool IntegralNormals::scan_rows(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s, int row_begin,
                                int row_end, RowCallback cb, void* fn) {
  if (!view.organized || view.width < 3 || view.height < 3) return false;
  const int W = view.width, H = view.height;
  const int k = std::max(1, int(s.smoothing));
  const int h0 = k / 2, h1 = k - 1 - h0;  // window [x − h0, x + h1], as cv::boxFilter's centred anchor
  const int out_begin = std::clamp(row_begin, 0, H);
  const int out_end = row_end < 0 ? H : std::clamp(row_end, out_begin, H);
  if (out_begin == out_end) return true;
  factor_ = float(s.depth_change_factor);
  // Running sums start at the restart row at or before the first output row.
  const int first = out_begin - out_begin % kRestartRows;
  const int rlo = std::max(0, first - h0), rhi = std::min(H, out_end + h1);  // difference rows read
  const int ulo = std::max(0, rlo - 1), uhi = std::min(H, rhi + 1);           // and the points they read
  usable_.resize(view.size);
  for (std::size_t i = std::size_t(ulo) * W, end = std::size_t(uhi) * W; i < end; ++i)
    usable_[i] = (usable ? usable[i] != 0 : true) && view.valid(i);

  ring_.resize(std::size_t(k) * W);
  columns_.assign(std::size_t(W + k), NormalWindow{});
  prefix_.resize(std::size_t(W + k));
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
        for (int u = 0; u < W; ++u) add(col[u], d[u]);
      }
    } else {
      const int r_old = v - 1 - h0;  // leaves the window; r_new (same slot) enters
      if (r_new < H) {
        difference_row(view, r_new, slot(r_new), col, r_old >= 0);
      } else if (r_old >= 0) {
        const NormalWindow* d = slot(r_old);
        for (int u = 0; u < W; ++u) subtract(col[u], d[u]);
      }
    }
    if (v < out_begin) continue;
    // Prefix sums along the padded row: prefix[j] = Σ columns_[0 .. j).
    NormalWindow w{};
    prefix_[0] = w;
    for (int j = 0; j + 1 < W + k; ++j) {
      add(w, columns_[std::size_t(j)]);
      prefix_[std::size_t(j) + 1] = w;
    }
    cb(fn, v, NormalRow(prefix_.data(), k));
  }
  return true;
}

}  // namespace homesight::seg
