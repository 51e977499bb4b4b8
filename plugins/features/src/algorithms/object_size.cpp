#include "algorithms/object_size.h"

#include <cstring>

#include "homesight/kernels/simd.h"

namespace homesight::features {

// A block's squared distances eight at a time (GCC's vector extension: two SSE instructions each
// in the baseline clone, one AVX2 instruction in the other), with a running maximum per lane:
// a maximum does not round and the squares are never NaN nor −0, so the lanes' largest is the
// block's. Each distance is rounded as written (no FMA in either clone): both clones give the
// scalar loop's bits.
HOMESIGHT_AVX2_CLONES float object_size(const float* x, const float* y, const float* z, std::size_t n) {
  if (n < 2) return 0.0f;
  typedef float Float8 __attribute__((vector_size(32)));
  constexpr std::size_t kBlock = 64, kLanes = 8;
  auto farthest = [&](std::size_t from, float& squared) {
    const float fx = x[from], fy = y[from], fz = z[from];
    std::size_t best = 0;
    squared = -1.0f;
    float d[kBlock];
    for (std::size_t b = 0; b < n; b += kBlock) {
      const std::size_t m = n - b < kBlock ? n - b : kBlock;
      float top = -1.0f;
      if (m == kBlock) {
        Float8 lane_top = {-1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f};
        for (std::size_t k = 0; k < kBlock; k += kLanes) {
          Float8 dx, dy, dz;  // copied in, not returned: an AVX value is no argument of the baseline's ABI
          std::memcpy(&dx, x + b + k, sizeof dx), std::memcpy(&dy, y + b + k, sizeof dy);
          std::memcpy(&dz, z + b + k, sizeof dz);
          dx -= fx, dy -= fy, dz -= fz;
          const Float8 dk = dx * dx + (dy * dy + dz * dz);  // Eigen's squaredNorm order
          std::memcpy(d + k, &dk, sizeof dk);
          lane_top = dk > lane_top ? dk : lane_top;
        }
        for (std::size_t l = 0; l < kLanes; ++l) top = lane_top[l] > top ? lane_top[l] : top;
      } else {
        for (std::size_t k = 0; k < m; ++k) {
          const float dx = x[b + k] - fx, dy = y[b + k] - fy, dz = z[b + k] - fz;
          d[k] = dx * dx + (dy * dy + dz * dz);
          top = d[k] > top ? d[k] : top;
        }
      }
      if (!(top > squared)) continue;
      for (std::size_t k = 0; k < m; ++k)
        if (d[k] > squared) squared = d[k], best = b + k;
    }
    return best;
  };
  float squared = 0.0f;
  const std::size_t a = farthest(0, squared);
  farthest(a, squared);
  return std::sqrt(squared);
}

}  // namespace homesight::features
