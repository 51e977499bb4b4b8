// SPRH's atan2 (plugins/features/src/kernels/fast_atan2.h) against the C library's.
#include <cmath>

#include "kernels/fast_atan2.h"
#include "test_support.h"

using homesight::features::fast_atan2;

TEST_CASE("fast_atan2 matches std::atan2 to within 1e-6 rad on every octant") {
  double worst = 0;
  for (int a = 0; a < 20000; ++a) {
    const double t = -M_PI + 2 * M_PI * (a + 0.37) / 20000;
    for (double r : {1e-3, 0.5, 1.0, 7.0}) {
      const float y = static_cast<float>(r * std::sin(t)), x = static_cast<float>(r * std::cos(t));
      worst = std::max(worst, std::abs(static_cast<double>(fast_atan2(y, x)) - std::atan2(double(y), double(x))));
    }
  }
  MESSAGE("largest error: " << worst << " rad");
  CHECK(worst < 1e-6);
}

TEST_CASE("fast_atan2 on the axes and at the origin") {
  CHECK(fast_atan2(0.0f, 1.0f) == 0.0f);
  CHECK(fast_atan2(1.0f, 0.0f) == doctest::Approx(M_PI / 2));
  CHECK(fast_atan2(0.0f, -1.0f) == doctest::Approx(M_PI));
  CHECK(fast_atan2(-1.0f, 0.0f) == doctest::Approx(-M_PI / 2));
  CHECK(fast_atan2(1.0f, 1.0f) == doctest::Approx(M_PI / 4));
  CHECK(fast_atan2(0.0f, 0.0f) == 0.0f);
}
