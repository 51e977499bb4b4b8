#pragma once
// The features' random numbers: SplitMix64 (Steele, Lea & Flood 2014), chosen because its output
// is fully specified (std:: distributions differ between standard libraries) and a generator
// can be derived cheaply for each (seed, sample, segment), which keeps process() reentrant.
#include <cstdint>

namespace homesight::features {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  // A generator for one segment of one sample: the same triple always gives the same stream,
  // whatever order or thread the samples are processed in.
  static Rng derive(std::uint64_t seed, std::uint64_t sample_index, std::uint64_t segment_index) {
    std::uint64_t h = mix(seed ^ 0x6a09e667f3bcc908ull);
    h = mix(h ^ (sample_index + 0x9e3779b97f4a7c15ull));
    h = mix(h ^ (segment_index + 0xbb67ae8584caa73bull));
    return Rng(h);
  }

  std::uint64_t next() {
    state_ += kGamma;
    return mix(state_);
  }
  // Uniform in [0, n) for n < 2^32 (Lemire's multiply-shift; the bias is below 2^-32 · n).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Output k of the stream (counting from 0) is mix(state() + (k + 1) · kGamma): kernels that
  // draw many numbers at once compute them so, then skip() the stream past them.
  static constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ull;
  std::uint64_t state() const { return state_; }
  void skip(std::uint64_t count) { state_ += count * kGamma; }
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

}  // namespace homesight::features
