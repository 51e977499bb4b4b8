#pragma once
#include <vector>

#include "algorithms/cloud_view.h"
#include "algorithms/plane_fit.h"
#include "kernels/range_band.h"

namespace homesight::seg {

// The distance filter (thesis §4.3.2; the rule: in_range() in kernels/range_band.h). Returns
// the indices of the finite points with 0 < z ≤ max_distance, ascending.
std::vector<int> points_in_range(const CloudView& view, double max_distance);

// The distance filter and Algorithm 1 step 1 as one mark per pixel (RangeMark) over pixels
// [begin, end), with the labels the pixels start with (range_band_marks); no `calibrated`
// plane: an empty band. Counts added to `r`; r.first_band is the first band pixel's index once
// r.band > 0.
struct RangePass {
  std::size_t in_range = 0, band = 0;
  std::size_t first_band = 0;
};
void mark_range(const CloudView& view, std::size_t begin, std::size_t end, double max_distance,
                const PlaneCoefficients* calibrated, double band, std::uint8_t* mark, std::uint8_t* labels,
                RangePass& r);

}  // namespace homesight::seg
