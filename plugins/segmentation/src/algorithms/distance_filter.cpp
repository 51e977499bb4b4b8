#include "algorithms/distance_filter.h"

#include <cstring>

#include "algorithms/point_set.h"

namespace homesight::seg {

void mark_range(const CloudView& view, std::size_t begin, std::size_t end, double max_distance,
                const PlaneCoefficients* calibrated, double band, std::uint8_t* mark, std::uint8_t* labels,
                RangePass& r) {
  const PlaneF plane = calibrated ? plane_f(*calibrated) : PlaneF{};
  const RangeCounts c = range_band_marks(view.points + begin, end - begin, float(max_distance), plane,
                                         calibrated ? float(band) : 0.f, mark + begin, labels + begin);
  if (r.band == 0 && c.band > 0)
    r.first_band =
        std::size_t(static_cast<const std::uint8_t*>(std::memchr(mark + begin, kInBand, end - begin)) - mark);
  r.in_range += c.in_range, r.band += c.band;
}

std::vector<int> points_in_range(const CloudView& view, double max_distance) {
  thread_local Buffer<std::uint8_t> marks, labels;  // reused: a byte per pixel each
  marks.resize(view.size), labels.resize(view.size);
  RangePass r;
  mark_range(view, 0, view.size, max_distance, nullptr, 0.0, marks.data(), labels.data(), r);
  std::vector<int> out(r.in_range + 1);  // a spare slot for the last write
  // Every index written, the next one over it unless in range: no branch per pixel.
  const std::uint8_t* m = marks.data();
  std::size_t n = 0;
  for (std::size_t i = 0; i < view.size; ++i) out[n] = int(i), n += m[i] != kOut;
  out.resize(n);
  return out;
}

}  // namespace homesight::seg
