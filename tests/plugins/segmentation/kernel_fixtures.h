#pragma once
// Inputs for the kernel-versus-reference tests: points that hit every branch of the rules
// (NaN, ±inf, zero and negative depth, values on the thresholds), from fixed seeds.
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "homesight/types/frame.h"

namespace homesight::segtest {

inline std::vector<pcl::PointXYZRGBA> kernel_points(std::size_t n, unsigned seed, float zmax) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-3.f, 3.f), z(-0.5f, zmax + 1.f);
  std::uniform_int_distribution<int> kind(0, 15);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<pcl::PointXYZRGBA> out(n);
  for (auto& p : out) {
    p.x = xy(rng), p.y = xy(rng), p.z = z(rng);
    switch (kind(rng)) {
      case 0:
        p.x = p.y = p.z = nan;
        break;  // a Kinect hole
      case 1:
        p.x = nan;
        break;
      case 2:
        p.y = inf;
        break;
      case 3:
        p.z = -inf;
        break;
      case 4:
        p.z = inf;
        break;
      case 5:
        p.z = zmax;
        break;  // on the limit: kept
      case 6:
        p.z = 0.f;
        break;  // not in front of the camera
      case 7:
        p.z = -0.f;
        break;
      default:
        break;
    }
  }
  return out;
}

inline bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace homesight::segtest
