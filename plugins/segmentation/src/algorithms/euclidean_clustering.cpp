#include "algorithms/euclidean_clustering.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "algorithms/flat_hash.h"

namespace homesight::seg {

namespace {
struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> parent;
};
}  // namespace

std::vector<std::vector<int>> euclidean_clusters(const std::vector<Eigen::Vector3f>& points,
                                                 const PlaneCoefficients& plane, double tolerance) {
  const std::size_t n = points.size();
  std::vector<std::vector<int>> groups;
  if (n == 0) return groups;

  // An orthonormal basis (e1, e2) of the plane.
  Eigen::Vector3f nrm = plane.head<3>();
  if (!(nrm.norm() > 0.5f)) nrm = Eigen::Vector3f(0, -1, 0);
  nrm.normalize();
  Eigen::Vector3f e1 = std::fabs(nrm.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  e1 = (e1 - e1.dot(nrm) * nrm).normalized();
  const Eigen::Vector3f e2 = nrm.cross(e1);

  // Cells of side tol/√2: any two points of one cell are within tol, so a cell is joined in one
  // sweep, and a pair of cells needs a point-pair search only while they are still apart (and
  // stops at the first close pair). Projected voxels stack in columns, hundreds per cell; a
  // pairwise test inside cells cost O(k²) and made this the slowest stage of the segmentation.
  const float tol = float(tolerance), tol2 = tol * tol, inv = 1.f / (tol * float(M_SQRT1_2) * 0.999f);
  FlatIdMap cells(n / 2 + 16);
  std::vector<int> cell_of(n);
  std::vector<std::int64_t> cx, cy;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t gx = std::int64_t(std::floor(e1.dot(points[i]) * inv));
    const std::int64_t gy = std::int64_t(std::floor(e2.dot(points[i]) * inv));
    const int c = cells.insert(FlatIdMap::cell_key(gx, gy, 0));
    if (std::size_t(c) == cx.size()) cx.push_back(gx), cy.push_back(gy);
    cell_of[i] = c;
  }
  // Points grouped by cell (CSR).
  const std::size_t nc = cells.size();
  std::vector<int> start(nc + 1, 0), members(n);
  for (int c : cell_of) ++start[std::size_t(c) + 1];
  for (std::size_t c = 0; c < nc; ++c) start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[std::size_t(fill[cell_of[i]]++)] = int(i);
  }

  DisjointSets sets(n);
  for (std::size_t c = 0; c < nc; ++c)
    for (int k = start[c] + 1; k < start[c + 1]; ++k)
      sets.join(members[std::size_t(start[c])], members[std::size_t(k)]);
  // Points within tol are at most two cells apart: the 12 cells "after" a cell in its 5×5
  // neighbourhood (the other 12 see it).
  static const int kForward[12][2] = {{1, 0}, {2, 0},  {-2, 1}, {-1, 1}, {0, 1}, {1, 1},
                                      {2, 1}, {-2, 2}, {-1, 2}, {0, 2},  {1, 2}, {2, 2}};
  auto link_cells = [&](int a, int b) {
    const int ra = members[std::size_t(start[a])], rb = members[std::size_t(start[b])];
    if (sets.find(ra) == sets.find(rb)) return;
    for (int ia = start[a]; ia < start[a + 1]; ++ia) {
      const Eigen::Vector3f& p = points[std::size_t(members[std::size_t(ia)])];
      for (int ib = start[b]; ib < start[b + 1]; ++ib)
        if ((p - points[std::size_t(members[std::size_t(ib)])]).squaredNorm() <= tol2) {
          sets.join(ra, rb);
          return;
        }
    }
  };
  for (std::size_t c = 0; c < nc; ++c)
    for (const auto& d : kForward) {
      const int o = cells.find(FlatIdMap::cell_key(cx[c] + d[0], cy[c] + d[1], 0));
      if (o >= 0) link_cells(int(c), o);
    }

  std::vector<int> group_of(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const int r = sets.find(int(i));
    if (group_of[r] < 0) group_of[r] = int(groups.size()), groups.emplace_back();
    groups[std::size_t(group_of[r])].push_back(int(i));
  }
  std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return groups;
}

}  // namespace homesight::seg
