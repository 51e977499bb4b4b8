#pragma once
// The row kernels of the integral-image normals (thesis §3.3.4; algorithms/integral_normals.h):
// a row's points gathered into coordinate arrays, and its masked neighbour differences — the
// vectorised loops and the plain scalar loops they are tested against
// (tests/plugins/segmentation/test_kernel_normal_rows.cpp).
#include <cstddef>
#include <cstdint>

#include "homesight/types/frame.h"

namespace homesight::seg {

// Points [0, n) as arrays: a usable point (finite, and usable[u] != 0 when `usable` is given)
// as x, y, z and a factor 1, any other as 0, 0, 0 and 0 (its masked differences stay finite).
void gather_row(std::size_t n, const pcl::PointXYZRGBA* points, const std::uint8_t* usable, float* gx, float* gy,
                float* gz, float* gu);
void gather_row_reference(std::size_t n, const pcl::PointXYZRGBA* points, const std::uint8_t* usable, float* gx,
                          float* gy, float* gz, float* gu);

// Row differences over gathered rows padded by one point each side: c (this row), a (above),
// b (below), pixel u at u + 1. Eight floats a pixel into o: horizontal (Δx, Δy, Δz, 1) between
// u − 1 and u + 1 and vertical between the rows above and below, each where both neighbours are
// usable and no depth edge lies between them (|Δz| ≤ 2 · edge · (|z| + 1), PCL's threshold over
// two steps), else zero; no vertical ones when vertical_mask is 0.
struct GatheredRows {
  const float *cx, *cy, *cz, *cu, *ax, *ay, *az, *au, *bx, *by, *bz, *bu;
};
void masked_differences(std::size_t W, float edge, float vertical_mask, const GatheredRows& rows, float* o);
void masked_differences_reference(std::size_t W, float edge, float vertical_mask, const GatheredRows& rows, float* o);

}  // namespace homesight::seg
