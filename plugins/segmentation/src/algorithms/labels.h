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

}  // namespace homesight::seg
