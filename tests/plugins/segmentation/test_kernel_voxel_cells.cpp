// kernels/voxel_cells: the voxel grid's cells and its index back to full resolution equal their
// scalar references, over random points, cell boundaries, infinities, empty and one-point inputs.
#include <doctest/doctest.h>

#include <limits>
#include <random>
#include <vector>

#include "kernels/voxel_cells.h"

using namespace homesight;
using namespace homesight::seg;

TEST_CASE("voxel_cells equals its scalar reference") {
  std::mt19937 rng(51);
  std::uniform_real_distribution<float> u(-5.f, 5.f);
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> x, y, z;
  for (int k = 0; k < 3000; ++k) x.push_back(u(rng)), y.push_back(u(rng)), z.push_back(u(rng));
  // On cell boundaries, at zero of both signs, beyond the ±2^20 cells a key holds, infinite.
  const float edges[] = {0.f, -0.f, 0.02f, -0.02f, 0.04f, -0.06f, 1e9f, -1e9f, inf, -inf, 20971.5f, -20971.5f};
  for (float e : edges) x.push_back(e), y.push_back(-e), z.push_back(e);
  for (float leaf : {0.02f, 0.05f, 1.f})
    for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(5), x.size()}) {
      CAPTURE(leaf);
      CAPTURE(n);
      const std::size_t begin = x.size() - n;  // the edge cases are at the end
      std::vector<std::uint32_t> kx(n), ky(n), kz(n), rx(n), ry(n), rz(n);
      voxel_cells(n, 1.f / leaf, x.data() + begin, y.data() + begin, z.data() + begin, kx.data(), ky.data(), kz.data());
      voxel_cells_reference(n, 1.f / leaf, x.data() + begin, y.data() + begin, z.data() + begin, rx.data(), ry.data(),
                            rz.data());
      CHECK(kx == rx);
      CHECK(ky == ry);
      CHECK(kz == rz);
    }
  // The cells around zero: [-leaf, 0) and [0, leaf).
  const float px[] = {-0.01f, 0.01f, -0.f};
  std::uint32_t c[3], d[3], e[3];
  voxel_cells(3, 50.f, px, px, px, c, d, e);
  CHECK(c[0] == std::uint32_t(FlatIdMap::kCellOffset - 1));
  CHECK(c[1] == std::uint32_t(FlatIdMap::kCellOffset));
  CHECK(c[2] == std::uint32_t(FlatIdMap::kCellOffset));
}

TEST_CASE("voxel_members equals its scalar reference: a stable counting sort") {
  std::mt19937 rng(52);
  for (std::size_t voxels : {1, 3, 200})
    for (std::size_t n : {0, 1, 2, 1000}) {
      CAPTURE(voxels);
      CAPTURE(n);
      std::vector<int> voxel_of(n), index(n);
      std::uniform_int_distribution<int> pick(0, int(voxels) - 1);
      for (std::size_t k = 0; k < n; ++k) voxel_of[k] = pick(rng), index[k] = int(2 * k + (rng() % 2));
      std::vector<int> ko(voxels + 1, -7), km(n, -7), ro(voxels + 1, -7), rm(n, -7);
      voxel_members(voxel_of.data(), index.data(), n, voxels, ko.data(), km.data());
      voxel_members_reference(voxel_of.data(), index.data(), n, voxels, ro.data(), rm.data());
      CHECK(ko == ro);
      CHECK(km == rm);
      CHECK(ko.back() == int(n));
    }
}

TEST_CASE("voxel_members: every point in one voxel keeps the points' order") {
  const int voxel_of[] = {0, 0, 0, 0};
  const int index[] = {3, 8, 9, 40};
  int offsets[2], members[4];
  voxel_members(voxel_of, index, 4, 1, offsets, members);
  CHECK(offsets[0] == 0);
  CHECK(offsets[1] == 4);
  CHECK(std::vector<int>(members, members + 4) == std::vector<int>{3, 8, 9, 40});
}
