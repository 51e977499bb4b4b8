#pragma once
// The loops of the voxel grid (voxelize, algorithms/voxel_grid.h; thesis §4.3.4): each point's
// cell on the absolute grid floor(p / leaf), and the index from voxels back to the points at full
// resolution (a stable counting sort) — each with the plain scalar loop it is tested against
// (tests/plugins/segmentation/test_kernel_voxel_cells.cpp).
#include <cstddef>
#include <cstdint>

#include "algorithms/flat_hash.h"

namespace homesight::seg {

// The cell of coordinate v · inv, floor(v · inv) clamped to the ±2^20 cells a key holds and
// offset by FlatIdMap::kCellOffset (as unsigned, for FlatIdMap::offset_cell_key). ±inf clamps;
// NaN is not an input (the voxel grid sees only points the distance filter kept).
void voxel_cells(std::size_t n, float inv, const float* x, const float* y, const float* z, std::uint32_t* cx,
                 std::uint32_t* cy, std::uint32_t* cz);
void voxel_cells_reference(std::size_t n, float inv, const float* x, const float* y, const float* z, std::uint32_t* cx,
                           std::uint32_t* cy, std::uint32_t* cz);

// Points [0, n) with their voxels voxel_of[k] in [0, voxels): offsets[v] (voxels + 1 entries)
// is where voxel v's points start in `members`, which lists index[k] voxel by voxel, in point
// order within a voxel.
void voxel_members(const int* voxel_of, const int* index, std::size_t n, std::size_t voxels, int* offsets,
                   int* members);
void voxel_members_reference(const int* voxel_of, const int* index, std::size_t n, std::size_t voxels, int* offsets,
                             int* members);

}  // namespace homesight::seg
