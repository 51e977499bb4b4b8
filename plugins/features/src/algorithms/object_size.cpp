#include "algorithms/object_size.h"

#include "homesight/kernels/simd.h"

namespace homesight::features {

// Compiled for AVX2 too: eight squared distances an instruction, each rounded as written (no
// FMA in either clone), and a maximum does not round: both clones give the same size.
HOMESIGHT_AVX2_CLONES float object_size(const float* x, const float* y, const float* z, std::size_t n) {
  if (n < 2) return 0.0f;
  constexpr std::size_t kBlock = 64;
  auto farthest = [&](std::size_t from, float& squared) {
    const float fx = x[from], fy = y[from], fz = z[from];
    std::size_t best = 0;
    squared = -1.0f;
    float d[kBlock];
    for (std::size_t b = 0; b < n; b += kBlock) {
      const std::size_t m = n - b < kBlock ? n - b : kBlock;
      float top = -1.0f;
      for (std::size_t k = 0; k < m; ++k) {
        const float dx = x[b + k] - fx, dy = y[b + k] - fy, dz = z[b + k] - fz;
        d[k] = dx * dx + (dy * dy + dz * dz);  // Eigen's squaredNorm order
        top = d[k] > top ? d[k] : top;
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
