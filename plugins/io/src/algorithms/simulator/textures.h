#pragma once
// Solid textures: the albedo at a point of a primitive, from its local coordinates (metres), so
// patterns stick to the object whatever its pose.
#include <cmath>
#include <cstdint>

#include "geometry.h"
#include "rng.h"

namespace homesight::io::sim {

// The lattice hash of cell (x, y, z): the xor of one product per axis, then a 32-bit finaliser.
constexpr std::uint32_t kLatticeX = 0x8da6b343u, kLatticeY = 0xd8163841u, kLatticeZ = 0xcb1ab31fu;
// In place, on a 32-bit integer or a vector of them (GCC's vector extension: the same operations
// lane by lane; by reference, as an AVX value is no argument of the baseline's ABI).
template <class U>
inline void lattice_mix(U& h) {
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
}
inline std::uint32_t lattice_finalise(std::uint32_t h) {
  lattice_mix(h);
  return h;
}
// The top 24 bits of a finalised hash as a number in [0, 1).
inline float lattice_unit(std::uint32_t h) { return static_cast<float>(h >> 8) * (1.0f / 16777216.0f); }
inline std::uint32_t lattice_hash(int x, int y, int z, std::uint32_t seed) {
  return lattice_finalise(seed ^ (static_cast<std::uint32_t>(x) * kLatticeX) ^
                          (static_cast<std::uint32_t>(y) * kLatticeY) ^ (static_cast<std::uint32_t>(z) * kLatticeZ));
}
inline float lattice_value(int x, int y, int z, std::uint32_t seed) {
  return lattice_unit(lattice_hash(x, y, z, seed));
}

// floor() as an int, without the libm call: exact for |v| < 2^31 (texture coordinates are metres
// over feature sizes of millimetres at the least).
inline int floor_int(float v) {
  const int i = static_cast<int>(v);
  return i - (v < static_cast<float>(i));
}

inline float smoothstep(float t) { return t * t * (3 - 2 * t); }
inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

// Smooth value noise in [0, 1) with unit feature size (trilinear, smoothstep-weighted). The eight
// corner hashes are computed side by side as one vector (the xor of the axes' products is the
// lattice hash): GCC left the scalar loop unvectorised. Integers, and the top 24 bits convert to
// float exactly as signed, so every corner is lattice_value's number.
inline float value_noise(const Vec3& p, std::uint32_t seed) {
  typedef std::uint32_t U8 __attribute__((vector_size(32)));
  typedef std::int32_t I8 __attribute__((vector_size(32)));
  typedef float F8 __attribute__((vector_size(32)));
  typedef float F4 __attribute__((vector_size(16)));
  const int x = floor_int(p[0]), y = floor_int(p[1]), z = floor_int(p[2]);
  const float tx = smoothstep(p[0] - static_cast<float>(x)), ty = smoothstep(p[1] - static_cast<float>(y)),
              tz = smoothstep(p[2] - static_cast<float>(z));
  const std::uint32_t x0 = static_cast<std::uint32_t>(x) * kLatticeX,
                      x1 = static_cast<std::uint32_t>(x + 1) * kLatticeX;
  const std::uint32_t y0 = static_cast<std::uint32_t>(y) * kLatticeY,
                      y1 = static_cast<std::uint32_t>(y + 1) * kLatticeY;
  const std::uint32_t z0 = static_cast<std::uint32_t>(z) * kLatticeZ,
                      z1 = static_cast<std::uint32_t>(z + 1) * kLatticeZ;
  U8 h = seed ^ U8 { x0, x1, x0, x1, x0, x1, x0, x1 } ^ U8 { y0, y0, y1, y1, y0, y0, y1, y1 } ^
         U8 { z0, z0, z0, z0, z1, z1, z1, z1 };
  lattice_mix(h);
  const F8 c = __builtin_convertvector(I8(h >> 8), F8) * (1.0f / 16777216.0f);  // corner (i & 1, i >> 1 & 1, i >> 2)
  // The four lerps along x side by side: a + (b - a)·t lane by lane.
  const F4 a = {c[0], c[2], c[4], c[6]}, b = {c[1], c[3], c[5], c[7]};
  const F4 cx = a + (b - a) * tx;
  return lerp(lerp(cx[0], cx[1], ty), lerp(cx[2], cx[3], ty), tz);
}

// The scalar reference of value_noise (tests compare the two).
inline float value_noise_scalar(const Vec3& p, std::uint32_t seed) {
  const int x = floor_int(p[0]), y = floor_int(p[1]), z = floor_int(p[2]);
  const float tx = smoothstep(p[0] - static_cast<float>(x)), ty = smoothstep(p[1] - static_cast<float>(y)),
              tz = smoothstep(p[2] - static_cast<float>(z));
  const std::uint32_t hx[2] = {static_cast<std::uint32_t>(x) * kLatticeX,
                               static_cast<std::uint32_t>(x + 1) * kLatticeX};
  const std::uint32_t hy[2] = {static_cast<std::uint32_t>(y) * kLatticeY,
                               static_cast<std::uint32_t>(y + 1) * kLatticeY};
  const std::uint32_t hz[2] = {static_cast<std::uint32_t>(z) * kLatticeZ,
                               static_cast<std::uint32_t>(z + 1) * kLatticeZ};
  float c[8];  // corner (i & 1, i >> 1 & 1, i >> 2)
  for (int i = 0; i < 8; ++i) c[i] = lattice_unit(lattice_finalise(seed ^ hx[i & 1] ^ hy[(i >> 1) & 1] ^ hz[i >> 2]));
  const float c00 = lerp(c[0], c[1], tx), c10 = lerp(c[2], c[3], tx);
  const float c01 = lerp(c[4], c[5], tx), c11 = lerp(c[6], c[7], tx);
  return lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz);
}

// value_noise(p.x, p.y, 0): with z on the lattice, tz = 0 and the upper corners weigh exactly
// nothing, so four hashes give the same number (z = 0 contributes 0 · kLatticeZ = 0).
inline float value_noise_z0(float px, float py, std::uint32_t seed) {
  const int x = floor_int(px), y = floor_int(py);
  const float tx = smoothstep(px - static_cast<float>(x)), ty = smoothstep(py - static_cast<float>(y));
  const std::uint32_t hx[2] = {static_cast<std::uint32_t>(x) * kLatticeX,
                               static_cast<std::uint32_t>(x + 1) * kLatticeX};
  const std::uint32_t hy[2] = {static_cast<std::uint32_t>(y) * kLatticeY,
                               static_cast<std::uint32_t>(y + 1) * kLatticeY};
  // The four corners as one vector, as in value_noise.
  typedef std::uint32_t U4 __attribute__((vector_size(16)));
  typedef std::int32_t I4 __attribute__((vector_size(16)));
  typedef float F4 __attribute__((vector_size(16)));
  U4 h = seed ^ U4 { hx[0], hx[1], hx[0], hx[1] } ^ U4 { hy[0], hy[0], hy[1], hy[1] };
  lattice_mix(h);
  const F4 c = __builtin_convertvector(I4(h >> 8), F4) * (1.0f / 16777216.0f);
  return lerp(lerp(c[0], c[1], tx), lerp(c[2], c[3], tx), ty);
}

inline Vec3 texture_albedo(const Material& m, const Vec3& p) {
  switch (m.texture) {
    case Texture::Uniform:
      return m.albedo;
    case Texture::Stripes:
      return (floor_int(p[m.axis] / m.scale) & 1) ? m.albedo2 : m.albedo;
    case Texture::Checker: {
      const int s = floor_int(p[0] / m.scale) + floor_int(p[1] / m.scale) + floor_int(p[2] / m.scale);
      return (s & 1) ? m.albedo2 : m.albedo;
    }
    case Texture::Noise: {
      const float n = value_noise(p / m.scale, 17u);
      return m.albedo + (m.albedo2 - m.albedo) * n;
    }
    case Texture::Panel: {
      if ((p.array() < m.panel_lo.array()).any() || (p.array() > m.panel_hi.array()).any()) return m.albedo;
      // Printed lines of "text" every `scale` metres, inside a margin of the panel.
      const Vec3 lo = m.panel_lo, hi = m.panel_hi, ext = hi - lo;
      const int across = ext[0] > ext[1] ? 0 : 1;  // the panel's horizontal axis
      const float a = (p[across] - lo[across]) / ext[across], b = (p[2] - lo[2]) / ext[2];
      const float row = (p[2] - lo[2]) / m.scale;
      const bool text = a > 0.12f && a < 0.88f && b > 0.15f && b < 0.85f && row - std::floor(row) < 0.35f;
      return text ? Vec3(m.albedo2 * 0.3f) : m.albedo2;
    }
    case Texture::Wood: {
      const float plank_w = m.scale;
      const int plank = floor_int(p[1] / plank_w);
      // Planks 1.2 m long, ends staggered per plank.
      const float along = p[0] + 0.37f * static_cast<float>(plank);
      const float in_plank = p[1] / plank_w - std::floor(p[1] / plank_w);
      const float in_len = along / 1.2f - std::floor(along / 1.2f);
      if (in_plank < 0.03f || in_len < 0.005f) return m.albedo2;
      const float tint = 0.85f + 0.3f * lattice_value(plank, floor_int(along / 1.2f), 0, 5u);
      const float grain = 0.8f + 0.4f * value_noise_z0(p[0] * 3.0f, p[1] * 40.0f, 9u);
      return m.albedo * (tint * grain);
    }
    case Texture::Tiles: {
      const float u = p[0] / m.scale, v = p[1] / m.scale;
      const float fu = u - std::floor(u), fv = v - std::floor(v);
      if (fu < 0.03f || fv < 0.03f) return m.albedo2;
      const float tint = 0.92f + 0.16f * lattice_value(floor_int(u), floor_int(v), 1, 3u);
      return m.albedo * tint;
    }
    case Texture::Carpet: {
      const float n = 0.75f + 0.5f * value_noise(p / m.scale, 23u);
      return m.albedo * n;
    }
  }
  return m.albedo;
}

inline float luminance(const Vec3& c) { return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]; }

}  // namespace homesight::io::sim
