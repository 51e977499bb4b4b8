#include "surflet_pairs.h"

#include <cmath>

#include "fast_atan2.h"
#include "homesight/kernels/simd.h"

namespace homesight::features {
namespace {

// The loop of relate_surflet_pairs, over 17 arrays: vectorises, its restrict parameters kept
// (simd.h: a function of its own). Compiled for AVX2 too (8 pairs an instruction; no FMA in
// either clone, so both round every operation as written).
HOMESIGHT_AVX2_CLONES void relate(std::size_t count, const float* __restrict p1x, const float* __restrict p1y,
                                  const float* __restrict p1z, const float* __restrict n1x, const float* __restrict n1y,
                                  const float* __restrict n1z, const float* __restrict p2x, const float* __restrict p2y,
                                  const float* __restrict p2z, const float* __restrict n2x, const float* __restrict n2y,
                                  const float* __restrict n2z, float* __restrict alpha, float* __restrict cos_phi,
                                  float* __restrict cos_theta, float* __restrict distance,
                                  std::int32_t* __restrict ok) {
  for (std::size_t k = 0; k < count; ++k) {
    const float ex = p2x[k] - p1x[k], ey = p2y[k] - p1y[k], ez = p2z[k] - p1z[k];
    const float d = std::sqrt(ex * ex + (ey * ey + ez * ez));
    const float c1 = (n1x[k] * ex + (n1y[k] * ey + n1z[k] * ez)) / d;
    const float c2 = (n2x[k] * ex + (n2y[k] * ey + n2z[k] * ez)) / d;
    const bool swap = std::abs(c1) < std::abs(c2);
    const float ux = swap ? n2x[k] : n1x[k], uy = swap ? n2y[k] : n1y[k], uz = swap ? n2z[k] : n1z[k];
    const float tx = swap ? n1x[k] : n2x[k], ty = swap ? n1y[k] : n2y[k], tz = swap ? n1z[k] : n2z[k];
    const float dx = swap ? -ex : ex, dy = swap ? -ey : ey, dz = swap ? -ez : ez;  // p_t − p_s
    float vx = dy * uz - dz * uy, vy = dz * ux - dx * uz, vz = dx * uy - dy * ux;  // (p_t − p_s) × u
    const float vn = std::sqrt(vx * vx + (vy * vy + vz * vz));
    ok[k] = (d > 0.0f) & (vn > 1e-12f * d);
    vx /= vn, vy /= vn, vz /= vn;
    const float wx = uy * vz - uz * vy, wy = uz * vx - ux * vz, wz = ux * vy - uy * vx;  // u × v
    alpha[k] = fast_atan2(wx * tx + (wy * ty + wz * tz), ux * tx + (uy * ty + uz * tz));
    cos_phi[k] = swap ? -c2 : c1;
    cos_theta[k] = vx * tx + (vy * ty + vz * tz);
    distance[k] = d;
  }
}

// Pair k draws the stream's outputs 2k and 2k + 1. Integer arithmetic, the same in every lane
// width: compiled for AVX-512 (64-bit multiplies in one instruction; AVX2 composes them of three
// 32-bit ones, no faster than scalar code) and for the x86-64 baseline.
#if defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v4", "default")))
#endif
void sample(std::uint64_t state, std::uint32_t n, std::size_t count, std::uint32_t* __restrict first,
            std::uint32_t* __restrict second) {
  const std::uint64_t others = n - 1;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint64_t s = state + (2 * static_cast<std::uint64_t>(k) + 1) * Rng::kGamma;
    const std::uint64_t a = Rng::mix(s) >> 32, b = Rng::mix(s + Rng::kGamma) >> 32;
    const auto f = static_cast<std::uint32_t>((a * n) >> 32), g = static_cast<std::uint32_t>((b * others) >> 32);
    first[k] = f;
    second[k] = g + (g >= f);
  }
}

}  // namespace

void sample_surflet_pairs(Rng& rng, std::uint32_t n, std::size_t count, std::uint32_t* first, std::uint32_t* second) {
  sample(rng.state(), n, count, first, second);
  rng.skip(2 * static_cast<std::uint64_t>(count));
}

void relate_surflet_pairs(const SurfletPairBatch& in, std::size_t count, const SurfletRelations& out) {
  relate(count, in.p1x, in.p1y, in.p1z, in.n1x, in.n1y, in.n1z, in.p2x, in.p2y, in.p2z, in.n2x, in.n2y, in.n2z,
         out.alpha, out.cos_phi, out.cos_theta, out.distance, out.ok);
}

}  // namespace homesight::features
