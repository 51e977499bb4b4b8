#pragma once
// Partial views for training: copies of a segment as the image's border would cut it. A robot
// sees big or near objects cut by the side of the image, while offline training views show them
// whole; a global histogram of a cut view is far from every whole view of its object (docs/
// recognition-quality.md: SPRH's 1-NN is 100 % right on whole tour views, 67 % on cut ones).
#include <vector>

#include "algorithms/cloud_view.h"
#include "homesight/types/segment.h"

namespace homesight::seg {

enum class ImageSide { Left, Right, Top, Bottom };

struct PartialViewSettings {
  std::vector<double> keep;      // fractions of the segment's image extent kept, each in (0, 1)
  std::vector<ImageSide> sides;  // which image border does the cutting
  std::size_t min_points = 200;  // smaller parts are not made
};

// The parts of `segment` (index `index` of its list) for every side and kept fraction: the
// points beyond a line parallel to that image border, at (1 - keep) of the segment's bounding
// box from it. Each part carries part_of = index, its own centroid and box. Needs an organized
// cloud and the segment's bounding box (else no parts).
Segments partial_views(const CloudView& view, const Segment& segment, int index, const PartialViewSettings& settings);

}  // namespace homesight::seg
