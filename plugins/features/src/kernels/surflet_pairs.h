#pragma once
// The surflet-pair relation of thesis §3.3.7 (Wahl et al. 2003) for a batch of pairs at once.
// SPRH relates 10,000 random pairs per segment; one pair at a time, with a branch for the
// reference surflet and a call per angle, a pair cost ~70 ns. Here the pairs' points and normals
// are laid out one array per coordinate and the relation is computed without a branch, so the
// compiler runs four pairs per instruction (SSE) — the same arithmetic in the same order as the
// scalar definition with Eigen (tests/plugins/features/test_surflet_pairs.cpp compares them bit
// for bit).
#include <cstddef>
#include <cstdint>

#include "algorithms/rng.h"

namespace homesight::features {

// A batch of surflet pairs: point and unit normal of the first (p1, n1) and second (p2, n2)
// surflet of each pair, one array per coordinate.
struct SurfletPairBatch {
  static constexpr std::size_t kSize = 256;
  float p1x[kSize], p1y[kSize], p1z[kSize], n1x[kSize], n1y[kSize], n1z[kSize];
  float p2x[kSize], p2y[kSize], p2z[kSize], n2x[kSize], n2y[kSize], n2z[kSize];
};

// The four relations of each pair, and whether it has them: arrays of at least as many pairs as
// are related into them.
struct SurfletRelations {
  float *alpha, *cos_phi, *cos_theta, *distance;
  std::int32_t* ok;  // 1: the pair has a relation (as wide as a float, so the loop vectorises)
  // The same arrays from pair k on.
  SurfletRelations at(std::size_t k) const { return {alpha + k, cos_phi + k, cos_theta + k, distance + k, ok + k}; }
};

// Thesis §3.3.7: the reference surflet is the one whose normal makes the smaller angle with the
// line joining the points (eq. 3.1); the frame is u = n_s (eq. 3.2),
// v = (p_t − p_s) × u / |(p_t − p_s) × u| (eq. 3.3), w = u × v (eq. 3.4); then
// α = atan2(w·n_t, u·n_t) (eq. 3.5), cos φ = u·(p_t − p_s)/d (eq. 3.6), cos θ = v·n_t (eq. 3.7),
// d = |p_t − p_s| (eq. 3.8). φ and θ are kept as cosines (Wahl quantises them uniformly in
// [−1, 1]). A pair has no relation (ok false, the values meaningless) when its points coincide
// or the normal lies along the line. Sums run a0 + (a1 + a2), as Eigen's dot and norm of a
// 3-vector do. The first `count` pairs of the batch.
void relate_surflet_pairs(const SurfletPairBatch& in, std::size_t count, const SurfletRelations& out);

// SPRH's random pairs (thesis §5.3.4): pair k joins surflet first[k] = rng.below(n) and a
// different one, second[k] = rng.below(n − 1) skipping first[k], drawn in that order (the
// scalar reference in tests/plugins/features/test_surflet_pairs.cpp). The stream's outputs are
// computed from their position in it (Rng::state), not one after the other, so the pairs
// vectorise; `rng` is left where those calls would leave it. n ≥ 2.
void sample_surflet_pairs(Rng& rng, std::uint32_t n, std::size_t count, std::uint32_t* first, std::uint32_t* second);

}  // namespace homesight::features
