#include "bvh.h"

#include <algorithm>
#include <numeric>

namespace homesight::io::sim {

namespace {

float half_area(const Box3& b) {
  if (b.isEmpty()) return 0.0f;
  const Vec3 e = b.sizes();
  return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
}

// Is the box entirely on the negative side of one of the frustum's planes?
bool outside(const Frustum& f, const Box3& b) {
  for (const Vec3& n : f.normals) {
    // The box corner farthest along n (the "p-vertex").
    const Vec3 p(n[0] >= 0 ? b.max()[0] : b.min()[0], n[1] >= 0 ? b.max()[1] : b.min()[1],
                 n[2] >= 0 ? b.max()[2] : b.min()[2]);
    if (n.dot(p - f.origin) < 0.0f) return true;
  }
  return false;
}

bool ray_box(const Box3& b, const Vec3& o, const Vec3& inv_d, float tmax) {
  float t0 = 0.0f, t1 = tmax;
  for (int i = 0; i < 3; ++i) {
    float a = (b.min()[i] - o[i]) * inv_d[i], c = (b.max()[i] - o[i]) * inv_d[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

void Bvh::build(const std::vector<Box3>& bounds, int leaf_size) {
  nodes_.clear();
  order_.resize(bounds.size());
  std::iota(order_.begin(), order_.end(), 0);
  prim_bounds_ = bounds;
  if (bounds.empty()) return;
  std::vector<Box3> work = bounds;
  std::vector<Vec3> centres(bounds.size());
  for (std::size_t i = 0; i < bounds.size(); ++i) centres[i] = bounds[i].center();
  nodes_.reserve(2 * bounds.size());
  build_node(work, centres, 0, static_cast<int>(bounds.size()), std::max(1, leaf_size));
}

int Bvh::build_node(std::vector<Box3>& bounds, std::vector<Vec3>& centres, int begin, int end, int leaf_size) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Box3 box, cbox;
  for (int i = begin; i < end; ++i) {
    box.extend(bounds[order_[i]]);
    cbox.extend(centres[order_[i]]);
  }
  nodes_[index].box = box;
  const int n = end - begin;
  if (n <= leaf_size) {
    nodes_[index].first = begin;
    nodes_[index].count = n;
    return index;
  }
  // Binned SAH over the widest centre axis (Wald 2007).
  int axis = 0;
  const Vec3 ext = cbox.sizes();
  if (ext[1] > ext[axis]) axis = 1;
  if (ext[2] > ext[axis]) axis = 2;
  int mid = begin + n / 2;
  if (ext[axis] > 1e-9f) {
    constexpr int kBins = 12;
    Box3 bin_box[kBins];
    int bin_count[kBins] = {};
    const float lo = cbox.min()[axis], scale = kBins / ext[axis];
    auto bin_of = [&](int prim) { return std::min(kBins - 1, static_cast<int>((centres[prim][axis] - lo) * scale)); };
    for (int i = begin; i < end; ++i) {
      const int b = bin_of(order_[i]);
      bin_box[b].extend(bounds[order_[i]]);
      ++bin_count[b];
    }
    float best_cost = 1e30f;
    int best_split = -1;
    for (int s = 1; s < kBins; ++s) {
      Box3 l, r;
      int nl = 0, nr = 0;
      for (int b = 0; b < s; ++b) l.extend(bin_box[b]), nl += bin_count[b];
      for (int b = s; b < kBins; ++b) r.extend(bin_box[b]), nr += bin_count[b];
      if (!nl || !nr) continue;
      const float cost = half_area(l) * nl + half_area(r) * nr;
      if (cost < best_cost) best_cost = cost, best_split = s;
    }
    if (best_split > 0) {
      auto it = std::partition(order_.begin() + begin, order_.begin() + end,
                               [&](int prim) { return bin_of(prim) < best_split; });
      mid = static_cast<int>(it - order_.begin());
    }
  }
  if (mid == begin || mid == end) {
    // Degenerate (all centres together): split by median so the tree still terminates.
    std::nth_element(order_.begin() + begin, order_.begin() + begin + n / 2, order_.begin() + end,
                     [&](int a, int b) { return centres[a][axis] < centres[b][axis]; });
    mid = begin + n / 2;
  }
  const int left = build_node(bounds, centres, begin, mid, leaf_size);
  const int right = build_node(bounds, centres, mid, end, leaf_size);
  nodes_[index].first = left;
  nodes_[index].right = right;
  nodes_[index].count = 0;
  return index;
}

void Bvh::query(const Frustum& f, std::vector<Candidate>& out) const {
  out.clear();
  if (nodes_.empty()) return;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top) {
    const BvhNode& node = nodes_[stack[--top]];
    if (outside(f, node.box)) continue;
    if (node.count) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int prim = order_[i];
        if (node.count > 1 && outside(f, prim_bounds_[prim])) continue;
        out.push_back({box_distance(prim_bounds_[prim], f.origin), prim});
      }
    } else if (top + 2 <= 128) {
      stack[top++] = node.right;
      stack[top++] = node.first;
    }
  }
  std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return a.near < b.near || (a.near == b.near && a.prim < b.prim);
  });
}

int Bvh::closest_hit(const std::vector<Primitive>& prims, const Vec3& origin, const Vec3& dir, float tmax,
                     float& t) const {
  int best = -1;
  t = tmax;
  if (nodes_.empty()) return best;
  const Vec3 inv_d = dir.cwiseInverse();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top) {
    const BvhNode& node = nodes_[stack[--top]];
    if (!ray_box(node.box, origin, inv_d, t)) continue;
    if (node.count) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const float tt = intersect_world(prims[order_[i]], origin, dir, 1e-6f, t);
        if (tt > 0.0f && tt < t) t = tt, best = order_[i];
      }
    } else if (top + 2 <= 128) {
      stack[top++] = node.right;
      stack[top++] = node.first;
    }
  }
  return best;
}

}  // namespace homesight::io::sim
