#include "kernels/voxel_cells.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "homesight/kernels/simd.h"

namespace homesight::seg {

namespace {

// Floor by truncation and correction, so that the loop vectorises (HOMESIGHT_KERNEL, simd.h).
HOMESIGHT_KERNEL void cells_of(std::size_t n, float inv, const float* __restrict x, const float* __restrict y,
                               const float* __restrict z, std::uint32_t* __restrict cx, std::uint32_t* __restrict cy,
                               std::uint32_t* __restrict cz) {
  constexpr std::int32_t kOffset = FlatIdMap::kCellOffset;
  const float lim = float(kOffset) - 1.f;
  auto cell = [lim](float v) {
    v = v < -lim ? -lim : v;
    v = v > lim ? lim : v;
    const std::int32_t t = std::int32_t(v);
    return std::uint32_t(t - std::int32_t(v < float(t)) + kOffset);
  };
  for (std::size_t k = 0; k < n; ++k) cx[k] = cell(x[k] * inv), cy[k] = cell(y[k] * inv), cz[k] = cell(z[k] * inv);
}

}  // namespace

void voxel_cells(std::size_t n, float inv, const float* x, const float* y, const float* z, std::uint32_t* cx,
                 std::uint32_t* cy, std::uint32_t* cz) {
  cells_of(n, inv, x, y, z, cx, cy, cz);
}

void voxel_cells_reference(std::size_t n, float inv, const float* x, const float* y, const float* z, std::uint32_t* cx,
                           std::uint32_t* cy, std::uint32_t* cz) {
  const float lim = float(FlatIdMap::kCellOffset) - 1.f;
  auto cell = [lim](float v) {
    const float c = std::floor(std::clamp(v, -lim, lim));
    return std::uint32_t(std::int32_t(c) + FlatIdMap::kCellOffset);
  };
  for (std::size_t k = 0; k < n; ++k) cx[k] = cell(x[k] * inv), cy[k] = cell(y[k] * inv), cz[k] = cell(z[k] * inv);
}

void voxel_members(const int* voxel_of, const int* index, std::size_t n, std::size_t voxels, int* offsets,
                   int* members) {
  std::fill(offsets, offsets + voxels + 1, 0);
  for (std::size_t k = 0; k < n; ++k) ++offsets[std::size_t(voxel_of[k]) + 1];
  for (std::size_t v = 0; v < voxels; ++v) offsets[v + 1] += offsets[v];
  std::vector<int> fill(offsets, offsets + voxels);
  for (std::size_t k = 0; k < n; ++k) members[std::size_t(fill[std::size_t(voxel_of[k])]++)] = index[k];
}

void voxel_members_reference(const int* voxel_of, const int* index, std::size_t n, std::size_t voxels, int* offsets,
                             int* members) {
  std::vector<std::pair<int, std::size_t>> order(n);  // (voxel, point), sorted
  for (std::size_t k = 0; k < n; ++k) order[k] = {voxel_of[k], k};
  std::sort(order.begin(), order.end());
  for (std::size_t v = 0; v <= voxels; ++v) offsets[v] = 0;
  for (std::size_t j = 0; j < n; ++j) {
    members[j] = index[order[j].second];
    ++offsets[std::size_t(order[j].first) + 1];
  }
  for (std::size_t v = 0; v < voxels; ++v) offsets[v + 1] += offsets[v];
}

}  // namespace homesight::seg
