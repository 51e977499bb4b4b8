#pragma once
// Per-pixel kernel of Algorithm 1 step 3 (thesis §4.3.3): points split by their height above
// the (refined) floor — the rule for one point, the loop over a run of marked pixels
// (vectorised) and the plain scalar loop it is tested against
// (tests/plugins/segmentation/test_kernel_floor_split.cpp).
#include <cstddef>
#include <cstdint>

#include "kernels/range_band.h"

namespace homesight::seg {

// Algorithm 1 step 3 (§4.3.3): at most `margin` above the floor (or below it) is floor; above
// `top` (max_height) is too high.
inline bool is_floor(float height, float margin) { return height <= margin; }
inline bool is_high(float height, float margin, float top) { return !(height <= margin) & (height > top); }

struct SplitCounts {
  std::size_t floor = 0, high = 0;
};

// Pixels [0, n) whose mark is not kOut: labels[i] = kFloor for floor points (others keep their
// label), rest[i] = 1 for the points that remain (neither floor nor too high), else 0.
SplitCounts floor_split_marks(const pcl::PointXYZRGBA* points, const std::uint8_t* mark, std::size_t n,
                              const PlaneF& floor, float margin, float top, std::uint8_t* labels, std::uint8_t* rest);
// The same, one branch at a time: the reference the kernel must equal.
SplitCounts floor_split_marks_reference(const pcl::PointXYZRGBA* points, const std::uint8_t* mark, std::size_t n,
                                        const PlaneF& floor, float margin, float top, std::uint8_t* labels,
                                        std::uint8_t* rest);

}  // namespace homesight::seg
