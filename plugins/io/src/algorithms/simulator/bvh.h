#pragma once
// A bounding volume hierarchy over the scene's primitives. The renderer queries it once per image
// tile with the tile's view frustum (all primary rays share the camera centre), then tests only
// the primitives the frustum touches, nearest first.
#include <array>
#include <vector>

#include "geometry.h"

namespace homesight::io::sim {

struct BvhNode {
  Box3 box;
  int first = 0;  // leaf: first index into Bvh::order; inner: index of the left child
  int right = 0;  // inner: index of the right child
  int count = 0;  // leaf: number of primitives; inner: 0
};

// A primitive the frustum touches, with a lower bound of its distance from the camera centre.
struct Candidate {
  float near;
  int prim;
};

// Four planes through the camera centre; a point p is inside when n . (p - origin) >= 0 for all.
struct Frustum {
  Vec3 origin;
  std::array<Vec3, 4> normals;
};

class Bvh {
 public:
  // Surface-area-heuristic build (binned), leaves of up to `leaf_size` primitives.
  void build(const std::vector<Box3>& bounds, int leaf_size = 2);
  // Every primitive whose box meets the frustum, sorted by `near` ascending.
  void query(const Frustum& f, std::vector<Candidate>& out) const;
  // Nearest hit along one world-space ray (index into the primitive list, -1 when none).
  int closest_hit(const std::vector<Primitive>& prims, const Vec3& origin, const Vec3& dir, float tmax, float& t) const;

  const std::vector<BvhNode>& nodes() const { return nodes_; }
  const std::vector<int>& order() const { return order_; }
  bool empty() const { return nodes_.empty(); }

 private:
  int build_node(std::vector<Box3>& bounds, std::vector<Vec3>& centres, int begin, int end, int leaf_size);
  std::vector<BvhNode> nodes_;
  std::vector<int> order_;
  std::vector<Box3> prim_bounds_;
};

// Distance from `p` to the box (0 inside).
inline float box_distance(const Box3& b, const Vec3& p) {
  const Vec3 d = (b.min() - p).cwiseMax(p - b.max()).cwiseMax(Vec3::Zero());
  return d.norm();
}

}  // namespace homesight::io::sim
