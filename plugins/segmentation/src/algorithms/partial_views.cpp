#include "algorithms/partial_views.h"

#include <cmath>

#include "algorithms/candidate_rejection.h"

namespace homesight::seg {

Segments partial_views(const CloudView& view, const Segment& segment, int index, const PartialViewSettings& settings) {
  Segments parts;
  if (!view.organized || segment.bbox.empty()) return parts;
  const BoundingBox& b = segment.bbox;
  const std::size_t width = std::size_t(view.width);
  for (ImageSide side : settings.sides) {
    const bool horizontal = side == ImageSide::Left || side == ImageSide::Right;
    const int lo = horizontal ? b.x0 : b.y0, hi = horizontal ? b.x1 : b.y1;
    const double extent = double(hi - lo + 1);
    for (double keep : settings.keep) {
      // The left border cuts away the object's left part: the kept pixels are the right ones.
      const bool keeps_high = side == ImageSide::Left || side == ImageSide::Top;
      const int first = keeps_high ? hi + 1 - int(std::lround(keep * extent)) : lo;
      const int last = keeps_high ? hi : lo - 1 + int(std::lround(keep * extent));
      Segment part;
      part.part_of = index;
      for (int i : segment.indices) {
        const std::size_t u = std::size_t(i) % width, v = std::size_t(i) / width;
        const int c = int(horizontal ? u : v);
        if (c >= first && c <= last) part.indices.push_back(i);
      }
      if (part.indices.size() < settings.min_points || part.indices.size() == segment.indices.size()) continue;
      describe_segment(view, part);
      parts.push_back(std::move(part));
    }
  }
  return parts;
}

}  // namespace homesight::seg
