#pragma once
// Counter-based randomness for the simulator: every random number is a pure function of
// (seed, what it is for, where it is), so a sample renders the same bytes whatever thread renders
// it and in whatever order. No std:: distributions: their output differs between libraries.
#include <cstdint>
#include <string>

namespace homesight::io::sim {

// SplitMix64 finaliser: a good 64-bit mixer (Steele et al. 2014).
inline std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}
inline std::uint64_t hash2(std::uint64_t a, std::uint64_t b) { return mix64(a ^ mix64(b + 0x9e3779b97f4a7c15ULL)); }
inline std::uint64_t hash3(std::uint64_t a, std::uint64_t b, std::uint64_t c) { return hash2(hash2(a, b), c); }
// FNV-1a of a string, to fold names (presets, purposes) into seeds.
inline std::uint64_t hash_string(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return mix64(h);
}

// Uniform in [0, 1) from the top 24 bits of a hash.
inline float unit_float(std::uint64_t h) { return static_cast<float>(h >> 40) * (1.0f / 16777216.0f); }

// A zero-mean, unit-variance, nearly Gaussian number from one hash: the Irwin-Hall sum of four
// 16-bit uniforms (exact variance, tails cut at ±3.46σ), far cheaper than Box-Muller per pixel.
inline float gauss_from_hash(std::uint64_t h) {
  const float s = static_cast<float>(h & 0xffff) + static_cast<float>((h >> 16) & 0xffff) +
                  static_cast<float>((h >> 32) & 0xffff) + static_cast<float>(h >> 48);
  // Each term is uniform on {0..65535}: mean 32767.5, variance (65536^2-1)/12.
  constexpr float kMean = 4.0f * 32767.5f;
  constexpr float kInvStd = 1.0f / 37837.23f;  // sqrt(4 * (65536^2 - 1) / 12)
  return (s - kMean) * kInvStd;
}

// A small sequential generator for scene construction (object placement, trajectories).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(mix64(seed ^ 0x5851f42d4c957f2dULL)) {}
  std::uint64_t next() { return mix64(state_ += 0x9e3779b97f4a7c15ULL); }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }
  double gauss() { return gauss_from_hash(next()); }

 private:
  std::uint64_t state_;
};

}  // namespace homesight::io::sim
