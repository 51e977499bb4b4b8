// kernels/floor_split: the vectorised floor split equals its scalar reference, pixel for pixel.
#include <doctest/doctest.h>

#include <limits>

#include "algorithms/labels.h"
#include "kernel_fixtures.h"
#include "kernels/floor_split.h"

using namespace homesight;
using namespace homesight::seg;

TEST_CASE("floor_split_marks equals its scalar reference") {
  const auto points = segtest::kernel_points(4096 + 21, 12, 3.f);
  std::mt19937 rng(13);
  std::vector<std::uint8_t> mark(points.size()), labels(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    mark[i] = std::uint8_t(rng() % 3), labels[i] = std::uint8_t(rng() % 6);
  const float inf = std::numeric_limits<float>::infinity();
  struct Limits {
    PlaneF plane;
    float margin, top;
  };
  const Limits limits[] = {{PlaneF{0.f, -0.96f, -0.28f, 1.1f}, 0.035f, 1.f},
                           {PlaneF{0.f, -1.f, 0.f, 0.f}, 0.f, 0.f},
                           {PlaneF{}, -inf, inf}};  // no floor: everything in range remains
  for (const Limits& lim : limits)
    for (std::size_t begin : {0, 1, 3})
      for (std::size_t n : {0, 1, 7, 16, 255, 4096}) {
        std::vector<std::uint8_t> l(labels.begin() + long(begin), labels.begin() + long(begin + n)), rl = l;
        std::vector<std::uint8_t> rest(n, 9), rrest(n, 9);
        const SplitCounts c = floor_split_marks(points.data() + begin, mark.data() + begin, n, lim.plane, lim.margin,
                                                lim.top, l.data(), rest.data());
        const SplitCounts r = floor_split_marks_reference(points.data() + begin, mark.data() + begin, n, lim.plane,
                                                          lim.margin, lim.top, rl.data(), rrest.data());
        CHECK(c.floor == r.floor);
        CHECK(c.high == r.high);
        CHECK(l == rl);
        CHECK(rest == rrest);
      }
}
