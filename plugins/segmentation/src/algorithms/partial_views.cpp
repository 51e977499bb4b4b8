#include "algorithms/partial_views.h"

#include <algorithm>
#include <cmath>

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
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i : segment.indices) {
        const int u = int(std::size_t(i) % width), v = int(std::size_t(i) / width);
        const int c = horizontal ? u : v;
        if (c < first || c > last) continue;
        part.indices.push_back(i);
        sum += view.points[i].getVector3fMap().cast<double>();
        if (part.bbox.empty()) part.bbox = BoundingBox{u, v, u, v};
        part.bbox.x0 = std::min(part.bbox.x0, u), part.bbox.x1 = std::max(part.bbox.x1, u);
        part.bbox.y0 = std::min(part.bbox.y0, v), part.bbox.y1 = std::max(part.bbox.y1, v);
      }
      if (part.indices.size() < settings.min_points || part.indices.size() == segment.indices.size()) continue;
      part.centroid = (sum / double(part.indices.size())).cast<float>();
      parts.push_back(std::move(part));
    }
  }
  return parts;
}

}  // namespace homesight::seg
