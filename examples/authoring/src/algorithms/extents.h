#pragma once
// Step 4's value type: a segment's size. A type that travels on an edge needs a stable name
// (HOMESIGHT_TYPE_NAME, inside namespace homesight), and a registration (step4_extent.cpp)
// that gives it a JSON form (taps) and a binary form (the cache).
#include <vector>

#include "homesight/value.h"

namespace ladder {

// The axis-aligned size of one segment's points, in metres: along the map's axes (x, y on the
// floor, z up) when the frame has a camera pose, else along the camera's.
struct Extent {
  float x = 0, y = 0, z = 0;
  float largest() const { return x > y ? (x > z ? x : z) : (y > z ? y : z); }
};
using Extents = std::vector<Extent>;  // one per segment, in segment order

}  // namespace ladder

namespace homesight {
HOMESIGHT_TYPE_NAME(ladder::Extents, "ladder.Extents");
}  // namespace homesight
