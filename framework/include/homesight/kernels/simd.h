#pragma once
// The vector idioms of the hot loops, in one place.
//
// - Float4 / Int4 / Double2: the GCC/Clang vector extension (SSE on x86-64, NEON on arm64).
//   Arithmetic is lane by lane, IEEE, in the order written: a kernel on Float4 gives the bits
//   its scalar reference gives. A comparison yields an Int4 mask (all ones or zero per lane).
// - HOMESIGHT_KERNEL on a loop function taking `__restrict` pointers: inlined into a caller,
//   GCC can lose the restrict, and a loop over arrays that may overlap then does not vectorise
//   (check the asm for packed instructions). Kept out of line, the loop vectorises; the call
//   costs nothing next to a row or a batch of work.
// - Masks instead of branches: a loop that selects (a ? b : c, or a 0/1 factor) vectorises;
//   one that branches per element does not, and mispredicts on noisy data.
// - HOMESIGHT_AVX2_CLONES on a hot function: it is compiled twice, for AVX2 and for the x86-64
//   baseline, and the loader picks one for the CPU (target_clones). Neither target has FMA, so
//   every float operation rounds as written and both clones give the same bits; AVX2 adds
//   8-lane 32-bit integer multiplies (hashes). GCC also inlines the callees into each clone
//   (flatten); Clang refuses the pair, so there only the function itself is cloned.
#include <cstdint>
#include <cstring>

#define HOMESIGHT_KERNEL __attribute__((noinline))
#if defined(__x86_64__) && defined(__clang__)
#define HOMESIGHT_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#elif defined(__x86_64__)
#define HOMESIGHT_AVX2_CLONES __attribute__((target_clones("avx2", "default"), flatten))
#else
#define HOMESIGHT_AVX2_CLONES
#endif

namespace homesight::kernels {

typedef float Float4 __attribute__((vector_size(16)));
typedef std::int32_t Int4 __attribute__((vector_size(16)));
typedef double Double2 __attribute__((vector_size(16)));

// Lane by lane: mask ? yes : no (mask lanes all ones or zero).
inline Float4 select(Int4 mask, Float4 yes, Float4 no) { return Float4((Int4(yes) & mask) | (Int4(no) & ~mask)); }

// Lane i of x, y, z, w is element i of a, b, c, d (a 4 × 4 transpose).
inline void transpose(const Float4& a, const Float4& b, const Float4& c, const Float4& d, Float4& x, Float4& y,
                      Float4& z, Float4& w) {
  x = Float4{a[0], b[0], c[0], d[0]}, y = Float4{a[1], b[1], c[1], d[1]};
  z = Float4{a[2], b[2], c[2], d[2]}, w = Float4{a[3], b[3], c[3], d[3]};
}

// Four floats from / to memory of any alignment.
inline Float4 load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, const Float4& v) { std::memcpy(p, &v, sizeof v); }

}  // namespace homesight::kernels
