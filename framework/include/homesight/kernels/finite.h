#pragma once
// Whether a float is finite (not ±inf, not NaN), the one spelling every hot loop uses.
//
// x·0 is ±0 for a finite x and NaN for an infinite or NaN one, and NaN == 0 is false: one
// multiply and one compare, no branch, no library call, so loops that test it vectorise; the
// same test on Float4 lanes (simd.h) gives a lane mask, so a kernel and its scalar reference
// test alike. It needs IEEE semantics (-ffinite-math-only may fold it to true): refused below.
#include "homesight/kernels/simd.h"

#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "homesight/kernels/finite.h needs IEEE NaN and inf: build without -ffinite-math-only (-ffast-math)"
#endif

namespace homesight::kernels {

inline bool finite(float x) { return x * 0.f == 0.f; }
// All three finite: each product is ±0 or NaN, and so is their sum (one compare, not three).
inline bool finite3(float x, float y, float z) { return x * 0.f + y * 0.f + z * 0.f == 0.f; }

// Lane i all ones when lane i of x is finite, else zero.
inline Int4 finite(Float4 x) {
  const Float4 zero = {0.f, 0.f, 0.f, 0.f};
  return x * zero == zero;
}

}  // namespace homesight::kernels
