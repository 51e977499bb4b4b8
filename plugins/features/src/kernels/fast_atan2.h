#pragma once
// atan2 without libm: glibc's atan2f costs about 40 ns here, more than the rest of an SPRH
// pair. Octant reduction plus the polynomial of Abramowitz & Stegun 4.4.49 for atan on [0, 1]
// (|error| ≤ 2e-8 rad, below float resolution); plain arithmetic, so the result is the same on
// every platform. atan2(±0, ±0) = 0; y = −0 counts as positive (π, not −π: the same angle).
// Selects instead of branches, so that a loop over many angles vectorises (surflet_pairs.h).
#include <cmath>

namespace homesight::features {

inline float fast_atan2(float y, float x) {
  constexpr float kPi = 3.14159265358979323846f, kHalfPi = 1.57079632679489661923f;
  const float ax = std::abs(x), ay = std::abs(y);
  const float hi = ax > ay ? ax : ay, lo = ax > ay ? ay : ax;
  const bool defined = hi > 0.0f;
  const float t = lo / (defined ? hi : 1.0f), t2 = t * t;
  float r = -0.0040540580f;
  r = r * t2 + 0.0218612288f;
  r = r * t2 - 0.0559098861f;
  r = r * t2 + 0.0964200441f;
  r = r * t2 - 0.1390853351f;
  r = r * t2 + 0.1994653599f;
  r = r * t2 - 0.3332985605f;
  r = r * t2 + 0.9999993329f;
  r *= t;
  r = ay > ax ? kHalfPi - r : r;
  r = x < 0.0f ? kPi - r : r;
  r = y < 0.0f ? -r : r;
  return defined ? r : 0.0f;
}

}  // namespace homesight::features
