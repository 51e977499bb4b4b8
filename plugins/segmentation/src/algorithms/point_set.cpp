#include "algorithms/point_set.h"

namespace homesight::seg {

PointSet gather(const CloudView& view, const std::vector<int>& indices) {
  PointSet out;
  const std::size_t n = indices.size();
  out.index.assign(indices.begin(), indices.end());
  out.x.resize(n), out.y.resize(n), out.z.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = view.points[indices[k]];
    out.x[k] = p.x, out.y[k] = p.y, out.z[k] = p.z;
  }
  return out;
}

PointSet merge(const PointSet& a, const PointSet& b) {
  PointSet out;
  out.resize(a.size() + b.size());
  std::size_t i = 0, j = 0, n = 0;
  for (; n < out.size(); ++n) {
    const bool from_a = j == b.size() || (i < a.size() && a.index[i] < b.index[j]);
    const PointSet& s = from_a ? a : b;
    const std::size_t k = from_a ? i++ : j++;
    out.index[n] = s.index[k], out.x[n] = s.x[k], out.y[n] = s.y[k], out.z[n] = s.z[k];
  }
  return out;
}

}  // namespace homesight::seg
