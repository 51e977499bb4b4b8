#pragma once
// The per-pixel codes of the segmentation label image (docs/segmentation.md, "Outputs"; the
// colours of the thesis' scene interpretation picture, figure 4-5, are given beside each).
#include <cstdint>

namespace homesight::seg {

enum Label : std::uint8_t {
  kInvalid = 0,   // no measurement (NaN)                          — grey
  kFloor = 1,     // on, below, or within the margin above the floor — red
  kWall = 2,      // a large vertical plane                         — blue
  kObject = 3,    // a kept object candidate                        — green
  kRejected = 4,  // a rejected candidate, or above the height limit — black
  kTooFar = 5,    // beyond the distance filter                     — white
};

// The label a pixel starts with, before the stages paint floor, walls and candidates: invalid,
// too far, or rejected (in range: what no later stage claims). Arithmetic, so pixel loops
// vectorise; in_range implies finite.
inline std::uint8_t start_label(bool finite, bool in_range) { return std::uint8_t(5 * finite - in_range); }
static_assert(kInvalid == 0 && kTooFar == 5 && kRejected == 4, "start_label computes the codes");

}  // namespace homesight::seg
