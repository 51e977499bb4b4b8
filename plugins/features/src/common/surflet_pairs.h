#pragma once
// The surflet-pair relation of thesis §3.3.7 (Wahl et al. 2003) for a batch of pairs at once.
// SPRH relates 10,000 random pairs per segment; one pair at a time, with a branch for the
// reference surflet and a call per angle, a pair cost ~70 ns. Here the pairs' points and normals
// are laid out one array per coordinate and the relation is computed without a branch, so the
// compiler runs four pairs per instruction (SSE) — the same arithmetic in the same order as the
// scalar definition with Eigen (tests/plugins/features/test_surflet_pairs.cpp compares them bit
// for bit).
#include <cmath>
#include <cstddef>

#include "fast_atan2.h"

namespace homesight::features {

// A batch of surflet pairs: point and unit normal of the first (p1, n1) and second (p2, n2)
// surflet of each pair, one array per coordinate.
struct SurfletPairBatch {
  static constexpr std::size_t kSize = 256;
  float p1x[kSize], p1y[kSize], p1z[kSize], n1x[kSize], n1y[kSize], n1z[kSize];
  float p2x[kSize], p2y[kSize], p2z[kSize], n2x[kSize], n2y[kSize], n2z[kSize];
};

// The four relations of each pair, and whether it has them.
struct SurfletRelations {
  static constexpr std::size_t kSize = SurfletPairBatch::kSize;
  float alpha[kSize], cos_phi[kSize], cos_theta[kSize], distance[kSize];
  bool ok[kSize];
};

// Thesis §3.3.7: the reference surflet is the one whose normal makes the smaller angle with the
// line joining the points (eq. 3.1); the frame is u = n_s (eq. 3.2),
// v = (p_t − p_s) × u / |(p_t − p_s) × u| (eq. 3.3), w = u × v (eq. 3.4); then
// α = atan2(w·n_t, u·n_t) (eq. 3.5), cos φ = u·(p_t − p_s)/d (eq. 3.6), cos θ = v·n_t (eq. 3.7),
// d = |p_t − p_s| (eq. 3.8). φ and θ are kept as cosines (Wahl quantises them uniformly in
// [−1, 1]). A pair has no relation (ok false, the values meaningless) when its points coincide
// or the normal lies along the line. Sums run a0 + (a1 + a2), as Eigen's dot and norm of a
// 3-vector do. The first `count` pairs of the batch.
inline void relate_surflet_pairs(const SurfletPairBatch& in, std::size_t count, SurfletRelations& out) {
  const float* __restrict p1x = in.p1x;
  const float* __restrict p1y = in.p1y;
  const float* __restrict p1z = in.p1z;
  const float* __restrict n1x = in.n1x;
  const float* __restrict n1y = in.n1y;
  const float* __restrict n1z = in.n1z;
  const float* __restrict p2x = in.p2x;
  const float* __restrict p2y = in.p2y;
  const float* __restrict p2z = in.p2z;
  const float* __restrict n2x = in.n2x;
  const float* __restrict n2y = in.n2y;
  const float* __restrict n2z = in.n2z;
  float* __restrict alpha = out.alpha;
  float* __restrict cos_phi = out.cos_phi;
  float* __restrict cos_theta = out.cos_theta;
  float* __restrict distance = out.distance;
  bool* __restrict ok = out.ok;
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

}  // namespace homesight::features
