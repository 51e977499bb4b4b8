#include "kinect.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "cloud_pool.h"
#include "homesight/kernels/simd.h"
#include "rng.h"
#include "textures.h"

namespace homesight::io::sim {

Eigen::Isometry3d camera_pose(double x, double y, double yaw, const CameraMount& mount) {
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0), up(0, 0, 1);
  const Eigen::Vector3d z = std::cos(mount.pitch) * heading - std::sin(mount.pitch) * up;  // forward, down
  const Eigen::Vector3d xr = heading.cross(up);                                            // right
  const Eigen::Vector3d yd = z.cross(xr);                                                  // down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = xr;
  T.linear().col(1) = yd;
  T.linear().col(2) = z;
  T.translation() = Eigen::Vector3d(x, y, mount.height);
  return T;
}

namespace {

constexpr int kTile = 16;
constexpr float kInf = std::numeric_limits<float>::infinity();

// Per-frame ray set-up of one primitive: its local ray is o + t·(M·(xn, yn, 1)).
// lo and hi are a box's slab bounds relative to the origin, the terms of intersect_box's
// (-h - o) and (h - o), computed once a frame.
struct PrimRay {
  Mat3 M;
  Vec3 o;
  Vec3 lo, hi;
};

// Eight pixels of a row side by side (two SSE registers on the baseline, one AVX register in
// the AVX2 clone): lane by lane IEEE, in the scalar code's order, so every lane has its bits.
typedef float Float8 __attribute__((vector_size(32)));
typedef std::int32_t Int8 __attribute__((vector_size(32)));
constexpr int kLanes = 8;

// What pass 1 leaves per pixel.
struct Scratch {
  std::vector<float> z;                // true depth along the optical axis (kInf on a miss)
  std::vector<int> prim;               // primitive hit, -1 on a miss
  std::vector<float> radiance;         // linear RGB, 3 per pixel
  std::vector<float> pdrop;            // probability the sensor loses this pixel's depth
  std::vector<float> znoisy;           // measured depth, NaN when invalid
  std::vector<float> field;            // coarse dropout noise grid
  std::vector<float> row;              // motion blur row buffer
  std::vector<std::uint8_t> shadowed;  // projector shadow mask
  std::vector<PrimRay> rays;
  std::vector<Candidate> cands;
  std::vector<std::uint64_t> h1, h2, h3;  // a row's random streams
  std::vector<float> xn;                  // (u - cx) / fx per column, and a lane group's worth of padding
  double irradiance[3] = {0, 0, 0};       // summed over the surface pixels, for white balance
};

// Not inlined: with the thread_local's address in hand GCC rematerialised it in the pixel
// loops, a __tls_get_addr call each time (1.5% of a pipeline run); through a call it is a plain
// reference.
__attribute__((noinline)) Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

inline Vec3 cross(const Vec3& a, const Vec3& b) { return a.cross(b); }

// Set up each primitive's local ray transform for a camera at (Rc, oc).
void setup_rays(const Scene& scene, const Mat3& Rc, const Vec3& oc, std::vector<PrimRay>& rays) {
  rays.resize(scene.prims.size());
  for (std::size_t i = 0; i < scene.prims.size(); ++i) {
    const Primitive& p = scene.prims[i];
    PrimRay& r = rays[i];
    r.M = p.R.transpose() * Rc;
    r.o = p.R.transpose() * (oc - p.t);
    if (p.shape == Shape::Ellipsoid) {
      for (int k = 0; k < 3; ++k) {
        r.M.row(k) /= p.size[k];
        r.o[k] /= p.size[k];
      }
    }
    for (int k = 0; k < 3; ++k) r.lo[k] = -p.size[k] - r.o[k], r.hi[k] = p.size[k] - r.o[k];
  }
}

Frustum tile_frustum(const Mat3& Rc, const Vec3& oc, float x0, float y0, float x1, float y1) {
  const std::array<Vec3, 4> c = {Rc * Vec3(x0, y0, 1), Rc * Vec3(x1, y0, 1), Rc * Vec3(x1, y1, 1),
                                 Rc * Vec3(x0, y1, 1)};
  const Vec3 centre = Rc * Vec3(0.5f * (x0 + x1), 0.5f * (y0 + y1), 1);
  Frustum f;
  f.origin = oc;
  for (int i = 0; i < 4; ++i) {
    Vec3 n = cross(c[i], c[(i + 1) % 4]);
    if (n.dot(centre) < 0) n = -n;
    f.normals[i] = n;
  }
  return f;
}

// The depth beyond which a surface stays farther than max_depth whatever its noise, so its
// depth is NaN: the Gaussian part is bounded (gauss_from_hash lies within ±2√3) and
// quantisation moves the disparity by q/2 at most, so d < fb / z + 3.5·σ + q stays below
// fb / max_depth. Pass 1 skips such a pixel's dropout probability and pass 2 its hashes and
// divisions (the rooms' far walls and floor: a third of an offline frame's pixels) without
// changing a byte; the 1 % slack and the whole q cover float rounding. No random stream is
// shared between pixels, so skipping one shifts nothing else. The σ is pass 2's.
float beyond_range_depth(const SensorModel& sensor) {
  const float fb = static_cast<float>(sensor.disparity_focal * sensor.baseline);
  const float q = static_cast<float>(sensor.subpixel);
  const float sigma_d = static_cast<float>(sensor.noise_coefficient) * fb;
  const float sigma_g = sensor.quantise ? std::sqrt(std::max(0.0f, sigma_d * sigma_d - q * q / 12.0f)) : sigma_d;
  const double reach = 3.5 * std::abs(static_cast<double>(sigma_g)) + (sensor.quantise ? q : 0.0);
  const double d_max = 0.99 * static_cast<double>(fb) / sensor.max_depth - reach;
  if (!(sensor.max_depth > 0.0) || !std::isfinite(sensor.max_depth) || !(fb > 0.0f) || !(d_max > 0.0)) return kInf;
  return static_cast<float>(static_cast<double>(fb) / d_max);
}

// c ? a : b by bits, without a branch.
inline float pick(bool c, float a, float b) {
  std::uint32_t ia, ib;
  std::memcpy(&ia, &a, sizeof ia);
  std::memcpy(&ib, &b, sizeof ib);
  const std::uint32_t m = 0u - static_cast<std::uint32_t>(c);
  const std::uint32_t r = (ia & m) | (ib & ~m);
  float out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

// Irradiance, highlights and dropout probability at a visible surface point.
struct Shading {
  Vec3 radiance;
  Vec3 irradiance;
  float pdrop;
};

// pdrop is left at 1 (never read) when z > z_far (see beyond_range_depth).
Shading shade(const Scene& scene, const SensorModel& sensor, const Primitive& prim, const Vec3& local,
              const Vec3& world, Vec3 normal, const Vec3& view, float z, float z_far) {
  const Material& m = scene.materials[prim.material];
  const Lighting& L = scene.light;
  if (normal.dot(view) < 0.0f) normal = -normal;  // thin parts seen from behind
  const Vec3 albedo = texture_albedo(m, local);
  Vec3 irradiance = L.ambient;
  Vec3 highlight = Vec3::Zero();
  // Ceiling lamp: Lambert with distance falloff, Blinn-Phong highlight.
  const Vec3 to_lamp = L.lamp_position - world;
  const float d2 = to_lamp.squaredNorm();
  const Vec3 l = to_lamp / std::sqrt(d2);
  const float att = 1.0f / (1.0f + L.lamp_falloff * d2);
  const float ndl = normal.dot(l);
  if (ndl > 0.0f) {
    irradiance += L.lamp_rgb * (ndl * att);
    if (m.specular > 0.0f) {
      const float ndh = std::max(0.0f, normal.dot((l + view).normalized()));
      highlight += L.lamp_rgb * (m.specular * att * std::pow(ndh, m.shininess));
    }
  }
  // Sunlight through the windows.
  float sun_irradiance = 0.0f;
  if (L.sun && !scene.windows.empty()) {
    const Vec3 s = -L.sun_direction;
    const float nds = normal.dot(s);
    if (nds > 0.0f) {
      for (const Window& w : scene.windows) {
        const float denom = s.dot(w.normal);
        if (denom > -1e-6f) continue;  // sun not coming in through this wall
        const float lambda = (w.centre - world).dot(w.normal) / denom;
        if (lambda <= 1e-3f) continue;
        const Vec3 q = world + lambda * s - w.centre;
        if (std::abs(q.dot(w.u)) < w.hu && std::abs(q.dot(w.v)) < w.hv) {
          irradiance += L.sun_rgb * nds;
          sun_irradiance = luminance(L.sun_rgb) * nds;
          if (m.specular > 0.0f) {
            const float ndh = std::max(0.0f, normal.dot((s + view).normalized()));
            highlight += L.sun_rgb * (m.specular * std::pow(ndh, m.shininess));
          }
          break;
        }
      }
    }
  }
  Shading out;
  out.radiance = albedo.cwiseProduct(irradiance) + highlight + m.emission;
  out.irradiance = irradiance;
  // Depth dropout (see SensorModel).
  if (m.no_depth || z > z_far) {
    out.pdrop = 1.0f;
    return out;
  }
  const float cos_i = std::min(1.0f, std::abs(normal.dot(view)));
  // Near-infrared reflectance: most dyes reflect NIR, so a saturated colour counts by its
  // strongest channel; black (carbon) absorbs it.
  const float rho = m.ir_albedo >= 0.0f ? m.ir_albedo : 0.5f * (albedo.mean() + albedo.maxCoeff());
  const float signal = rho * (0.35f + 0.65f * cos_i) * std::min(1.0f, static_cast<float>(sensor.range_ref) / z);
  // Whether a surface is dark follows the texture's noise, and the test waits on two divisions:
  // the factor is selected, not branched on (1 · x = x, so keep is the same number).
  const float dark = static_cast<float>(sensor.dark_albedo);
  const float f = 1.0f - signal / dark;
  float keep = pick(signal < dark, 1.0f - static_cast<float>(sensor.dark_dropout) * f * std::sqrt(f), 1.0f);
  if (m.specular > 0.0f)
    keep *= 1.0f - static_cast<float>(sensor.specular_dropout) * m.specular * std::min(1.0f, (1.0f - cos_i) / 0.7f);
  const float graze = static_cast<float>(sensor.grazing_cos);
  if (cos_i < graze) keep *= cos_i / graze;
  if (sun_irradiance > 0.0f)
    keep *= 1.0f - std::min(1.0f, static_cast<float>(sensor.sunlight_dropout) * sun_irradiance);
  out.pdrop = 1.0f - keep;
  return out;
}

// Box slab tests of eight rays at once, intersect_box's operations lane by lane: a lane whose
// slabs cross at any axis misses (t0 only grows and t1 only shrinks, so that is the scalar
// code's early return). t is the hit, or -1 in the lanes that miss (by reference: a vector
// return value would be ABI-dependent on the baseline).
inline __attribute__((always_inline)) void intersect_box8(const PrimRay& r, const Float8 (&d)[3], float tmin,
                                                          const Float8& tmax, Float8& t) {
  Float8 t0 = tmin - Float8{}, t1 = tmax;
  Int8 miss = {};
  for (int i = 0; i < 3; ++i) {
    const Float8 inv = 1.0f / d[i];
    const Float8 a = r.lo[i] * inv, b = r.hi[i] * inv;
    const Int8 swap = a > b;
    const Float8 lo = Float8((Int8(b) & swap) | (Int8(a) & ~swap));
    const Float8 hi = Float8((Int8(a) & swap) | (Int8(b) & ~swap));
    const Int8 up = lo > t0, down = hi < t1;
    t0 = Float8((Int8(lo) & up) | (Int8(t0) & ~up));
    t1 = Float8((Int8(hi) & down) | (Int8(t1) & ~down));
    miss |= t0 > t1;
  }
  const Int8 hit = ~miss & (t0 > tmin);
  const Float8 none = -1.0f - Float8{};
  t = Float8((Int8(t0) & hit) | (Int8(none) & ~hit));
}

// Pass 1: nearest hit per pixel, tile by tile (frustum-culled BVH candidates, nearest first),
// eight pixels of a tile row at a time: each lane tests the candidates the scalar loop would
// (a lane stops at the first candidate beyond its best hit, as the scalar loop breaks), boxes
// eight lanes at once, other shapes lane by lane; then each pixel is shaded in turn.
template <bool kShade>
void trace(const Scene& scene, const Mat3& Rc, const Vec3& oc, const Intrinsics& K, const SensorModel* sensor,
           float z_far, Scratch& s) {
  const int W = K.width, H = K.height;
  setup_rays(scene, Rc, oc, s.rays);
  const float fx = static_cast<float>(K.fx), fy = static_cast<float>(K.fy);
  const float cx = static_cast<float>(K.cx), cy = static_cast<float>(K.cy);
  s.xn.resize(static_cast<std::size_t>(W) + kLanes);
  for (int u = 0; u < W; ++u) s.xn[u] = (u - cx) / fx;
  // Summed here, not in Scratch, so the sums stay in registers (the same additions in the same order).
  double e0 = 0.0, e1 = 0.0, e2 = 0.0;
  // A pixel's shading, from its ray (xn, yn, 1) of length dn and nearest hit (best, bi).
  auto shade_pixel = [&](int idx, float xn, float yn, float dn, float best, int bi) {
    float* rad = &s.radiance[3 * idx];
    if (bi < 0) {
      rad[0] = scene.background[0], rad[1] = scene.background[1], rad[2] = scene.background[2];
      s.pdrop[idx] = 1.0f;
      return;
    }
    const Vec3 dc(xn, yn, 1.0f);
    const Primitive& p = scene.prims[bi];
    const PrimRay& r = s.rays[bi];
    Vec3 local = r.o + best * (r.M * dc);
    if (p.shape == Shape::Ellipsoid) local = local.cwiseProduct(p.size);
    const Vec3 dw = Rc * dc;
    const Vec3 world = oc + best * dw;
    const Vec3 normal = p.R * local_normal(p.shape, p.size, local);
    const Shading sh = shade(scene, *sensor, p, local, world, normal, -dw / dn, best, z_far);
    rad[0] = sh.radiance[0], rad[1] = sh.radiance[1], rad[2] = sh.radiance[2];
    e0 += sh.irradiance[0], e1 += sh.irradiance[1], e2 += sh.irradiance[2];
    s.pdrop[idx] = sh.pdrop;
  };
  for (int ty = 0; ty < H; ty += kTile) {
    for (int tx = 0; tx < W; tx += kTile) {
      const int u1 = std::min(W, tx + kTile), v1 = std::min(H, ty + kTile);
      const Frustum f = tile_frustum(Rc, oc, (tx - 0.5f - cx) / fx, (ty - 0.5f - cy) / fy, (u1 - 0.5f - cx) / fx,
                                     (v1 - 0.5f - cy) / fy);
      scene.bvh().query(f, s.cands);
      for (int v = ty; v < v1; ++v) {
        const float yn = (v - cy) / fy;
        const float yy = yn * yn;
        for (int u0 = tx; u0 < u1; u0 += kLanes) {
          const int lanes = std::min(kLanes, u1 - u0);
          Float8 xn;
          std::memcpy(&xn, &s.xn[u0], sizeof xn);
          Float8 dn = xn * xn + yy + 1.0f;
          for (int l = 0; l < kLanes; ++l) dn[l] = std::sqrt(dn[l]);
          Float8 best = kInf - Float8{};
          Int8 bi = -1 - Int8{};
          Int8 live = {};
          for (int l = 0; l < lanes; ++l) live[l] = -1;
          for (const Candidate& c : s.cands) {
            live &= ~(c.near > best * dn);  // every later candidate is farther still
            std::uint64_t w[4];
            std::memcpy(w, &live, sizeof w);
            if (!(w[0] | w[1] | w[2] | w[3])) break;
            const PrimRay& r = s.rays[c.prim];
            const Primitive& p = scene.prims[c.prim];
            Float8 t;
            if (p.shape == Shape::Box) {
              // (M·(xn, yn, 1))_k as Eigen sums it: M(k,0)·xn + (M(k,1)·yn + M(k,2)).
              const Float8 d[3] = {r.M(0, 0) * xn + (r.M(0, 1) * yn + r.M(0, 2)),
                                   r.M(1, 0) * xn + (r.M(1, 1) * yn + r.M(1, 2)),
                                   r.M(2, 0) * xn + (r.M(2, 1) * yn + r.M(2, 2))};
              intersect_box8(r, d, 1e-4f, best, t);
            } else {
              t = -1.0f - Float8{};
              for (int l = 0; l < lanes; ++l) {
                if (!live[l]) continue;
                const Vec3 dl = r.M * Vec3(xn[l], yn, 1.0f);
                t[l] = intersect_local(p.shape, p.size, r.o, dl, 1e-4f, best[l]);
              }
            }
            const Int8 closer = live & (t > 0.0f) & (t < best);
            best = Float8((Int8(t) & closer) | (Int8(best) & ~closer));
            bi = (c.prim & closer) | (bi & ~closer);
          }
          for (int l = 0; l < lanes; ++l) {
            const int idx = v * W + u0 + l;
            s.z[idx] = best[l];
            s.prim[idx] = bi[l];
            if constexpr (kShade) shade_pixel(idx, xn[l], yn, dn[l], best[l], bi[l]);
          }
        }
      }
    }
  }
  s.irradiance[0] = e0, s.irradiance[1] = e1, s.irradiance[2] = e2;
}

// Pass 1 with shading, for AVX2 and for the baseline (kernels/simd.h): most of its time is the
// solid textures' lattice hashes, 32-bit multiplies. A frame is the same bytes on either path.
HOMESIGHT_AVX2_CLONES void trace_shaded(const Scene& scene, const Mat3& Rc, const Vec3& oc, const Intrinsics& K,
                                        const SensorModel& sensor, float z_far, Scratch& s) {
  trace<true>(scene, Rc, oc, K, &sensor, z_far, s);
}

// sRGB-like transfer (gamma 1/2.2) to 8 bits, tabulated over [0, 1].
struct ToneTable {
  static constexpr int kSize = 4096;
  std::array<float, kSize + 1> v;
  ToneTable() {
    for (int i = 0; i <= kSize; ++i) v[i] = 255.0f * std::pow(static_cast<float>(i) / kSize, 1.0f / 2.2f);
  }
  float operator()(float x) const {
    if (x <= 0.0f) return 0.0f;
    if (x >= 1.0f) return 255.0f;
    return v[static_cast<int>(x * kSize + 0.5f)];
  }
};

// Independent random streams per pixel: one key per pixel, one mix per stream.
inline std::uint64_t pixel_key(std::uint64_t seed, int idx) {
  return mix64(seed ^ (static_cast<std::uint64_t>(idx) * 0x9e3779b97f4a7c15ULL));
}
inline std::uint64_t stream(std::uint64_t key, std::uint64_t s) { return mix64(key + s * 0xd1b54a32d192ed03ULL); }

// Streams 1 and 2 (depth noise, dropout) and stream 3 (colour noise) of a row's pixels idx0 ..
// idx0 + n - 1, in loops GCC vectorises with AVX-512's 64-bit multiplies, eight pixels an
// instruction (integers: the same bits). Without AVX-512DQ the passes hash pixel by pixel: a
// 64-bit multiply built from 32-bit ones (AVX2) is slower than the scalar one.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("arch=x86-64-v4"))) HOMESIGHT_KERNEL void depth_streams(std::uint64_t seed, int idx0, int n,
                                                                              std::uint64_t* __restrict h1,
                                                                              std::uint64_t* __restrict h2) {
  for (int i = 0; i < n; ++i) {
    const std::uint64_t key = pixel_key(seed, idx0 + i);
    h1[i] = stream(key, 1);
    h2[i] = stream(key, 2);
  }
}
__attribute__((target("arch=x86-64-v4"))) HOMESIGHT_KERNEL void colour_streams(std::uint64_t seed, int idx0, int n,
                                                                               std::uint64_t* __restrict h3) {
  for (int i = 0; i < n; ++i) h3[i] = stream(pixel_key(seed, idx0 + i), 3);
}
bool wide_hashes() {
  static const bool wide = __builtin_cpu_supports("avx512dq");
  return wide;
}
#else
void depth_streams(std::uint64_t, int, int, std::uint64_t*, std::uint64_t*) {}
void colour_streams(std::uint64_t, int, int, std::uint64_t*) {}
bool wide_hashes() { return false; }
#endif

// CDF of A + B with A ~ U(0, a), B ~ U(0, b), a >= b: maps the blended dropout noise back to ~U(0, 1).
// x is noise, so a branch per piece mispredicts; the three pieces' quotients are one packed
// division instead (each lane rounds as the scalar division would) and the piece is selected.
inline float trapezoid_cdf(float x, float a, float b) {
  const float ab2 = 2 * a * b, c = a + b - x;
  const kernels::Float4 q = kernels::Float4{x * x, x - 0.5f * b, c * c, 0.0f} / kernels::Float4{ab2, a, ab2, 1.0f};
  const float rise = q[0], middle = q[1], fall = 1.0f - q[2];
  float r = 1.0f;
  r = x < a + b ? fall : r;
  r = x < a ? middle : r;
  r = x < b ? rise : r;
  return x <= 0.0f ? 0.0f : r;
}

// Pass 2's per-pixel depth model (axial noise, quantisation, edge and dropout holes), for AVX2
// and the baseline as pass 1 (no FMA: the same bits).
HOMESIGHT_AVX2_CLONES void depth_pass(const SensorModel& sensor, int W, int H, std::uint64_t seed, float z_far, int gw,
                                      Scratch& s) {
  constexpr int kCell = 5;
  const float fb = static_cast<float>(sensor.disparity_focal * sensor.baseline);
  const float q = static_cast<float>(sensor.subpixel);
  const float sigma_d = static_cast<float>(sensor.noise_coefficient) * fb;
  const float sigma_g = sensor.quantise ? std::sqrt(std::max(0.0f, sigma_d * sigma_d - q * q / 12.0f)) : sigma_d;
  const float zmin = static_cast<float>(sensor.min_depth), zmax = static_cast<float>(sensor.max_depth);
  const float edge_thr = static_cast<float>(sensor.edge_threshold);
  const float edge_p = static_cast<float>(sensor.edge_dropout);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Dividing by a power of two is multiplying by its exact reciprocal (the Kinect's 1/8 pixel):
  // the same number, without a division per pixel.
  int q_exp = 0;
  const bool q_pow2 = std::frexp(q, &q_exp) == 0.5f && std::isfinite(1.0f / q) && std::isnormal(1.0f / q);
  const float inv_q = 1.0f / q;
  const bool wide = wide_hashes();
  s.h1.resize(W), s.h2.resize(W);
  const std::uint8_t* shadowed = s.shadowed.data();
  for (int v = 0; v < H; ++v) {
    if (wide) depth_streams(seed, v * W, W, s.h1.data(), s.h2.data());
    for (int u = 0; u < W; ++u) {
      const int idx = v * W + u;
      const float z = s.z[idx];
      s.znoisy[idx] = nan;
      if (s.prim[idx] < 0 || shadowed[idx] || z > z_far) continue;
      std::uint64_t key = 0;
      if (!wide) key = pixel_key(seed, idx);
      const std::uint64_t h2 = wide ? s.h2[u] : stream(key, 2);
      // Discontinuity: a 4-neighbour more than edge_thr·z away (or a miss).
      bool edge = false;
      if (u > 0) edge |= std::abs(s.z[idx - 1] - z) > edge_thr * z;
      if (u + 1 < W) edge |= std::abs(s.z[idx + 1] - z) > edge_thr * z;
      if (v > 0) edge |= std::abs(s.z[idx - W] - z) > edge_thr * z;
      if (v + 1 < H) edge |= std::abs(s.z[idx + W] - z) > edge_thr * z;
      // Which test drops a pixel is noise: the tests are or'ed, not branched on.
      bool drop = edge && unit_float(h2 << 24) < edge_p;
      const float p = s.pdrop[idx];
      if (p > 0.0f) {
        const float gx = static_cast<float>(u) / kCell, gy = static_cast<float>(v) / kCell;
        const int ix = static_cast<int>(gx), iy = static_cast<int>(gy);
        const float ax = gx - ix, ay = gy - iy;
        const float* f0 = &s.field[iy * gw + ix];
        const float* f1 = f0 + gw;
        const float coarse = (f0[0] * (1 - ax) + f0[1] * ax) * (1 - ay) + (f1[0] * (1 - ax) + f1[1] * ax) * ay;
        const float r = trapezoid_cdf(0.6f * coarse + 0.4f * unit_float(h2), 0.6f, 0.4f);
        drop |= r < p;
      }
      // Axial noise in disparity space, then quantisation to 1/8 pixel.
      float d = fb / z + sigma_g * gauss_from_hash(wide ? s.h1[u] : stream(key, 1));
      if (sensor.quantise) d = std::round(q_pow2 ? d * inv_q : d / q) * q;
      const float zm = fb / d;
      drop |= d <= 0.0f || zm < zmin || zm > zmax;
      s.znoisy[idx] = pick(drop, nan, zm);
    }
  }
}

// Pass 3's colour and cloud output, for AVX2 and the baseline as pass 1 (no FMA: the same bits).
HOMESIGHT_AVX2_CLONES void colour_pass(const Scene& scene, const Intrinsics& K, std::uint64_t seed, float gain,
                                       const float (&balance)[3], float cn, const ToneTable& tone, Scratch& s,
                                       Frame::Cloud& cloud, Frame& out) {
  const int W = K.width, H = K.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float icx = static_cast<float>(K.cx), icy = static_cast<float>(K.cy);
  const float ifx = 1.0f / static_cast<float>(K.fx), ify = 1.0f / static_cast<float>(K.fy);
  const bool wide = wide_hashes();
  s.h3.resize(W);
  for (int v = 0; v < H; ++v) {
    if (wide) colour_streams(seed, v * W, W, s.h3.data());
    for (int u = 0; u < W; ++u) {
      const std::size_t idx = static_cast<std::size_t>(v) * W + u;
      pcl::PointXYZRGBA& pt = cloud.points.emplace_back();
      const float z = s.znoisy[idx];
      const bool hole = std::isnan(z);  // holes are noise: selected, not branched on
      pt.x = pick(hole, nan, (u - icx) * ifx * z);
      pt.y = pick(hole, nan, (v - icy) * ify * z);
      pt.z = pick(hole, nan, z);
      const std::uint64_t h3 = wide ? s.h3[u] : stream(pixel_key(seed, static_cast<int>(idx)), 3);
      std::uint8_t rgb[3];
      for (int c = 0; c < 3; ++c) {
        const std::uint64_t bits = h3 >> (20 * c);
        const float tri =
            (static_cast<float>(bits & 0x3ff) + static_cast<float>((bits >> 10) & 0x3ff)) * (1.0f / 1024.0f) -
            1.0f;  // triangular on (-1, 1), std 1/sqrt(6)
        const float val = tone(gain * (balance[c] * s.radiance[3 * idx + c])) + cn * tri;
        // std::clamp's value, as minss/maxss rather than branches on noisy values
        rgb[c] = static_cast<std::uint8_t>(std::min(std::max(val, 0.0f), 255.0f) + 0.5f);
      }
      pt.r = rgb[0], pt.g = rgb[1], pt.b = rgb[2], pt.a = 255;
      const int prim = s.prim[idx];
      if (prim >= 0) {
        out.instance_labels[idx] = scene.prims[prim].instance;
        out.class_labels[idx] = hole ? 0 : scene.prims[prim].pixel_class;
      }
    }
  }
}

}  // namespace

void cast_depth(const Scene& scene, const Eigen::Isometry3d& camera_to_map, const Intrinsics& K, std::vector<float>& z,
                std::vector<int>& prim) {
  Scratch& s = scratch();
  const std::size_t n = static_cast<std::size_t>(K.width) * K.height;
  s.z.resize(n);
  s.prim.resize(n);
  trace<false>(scene, camera_to_map.linear().cast<float>(), camera_to_map.translation().cast<float>(), K, nullptr, kInf,
               s);
  z = s.z;
  prim = s.prim;
}

void render_frame(const Scene& scene, const Eigen::Isometry3d& camera_to_map, const SensorModel& sensor,
                  const RenderRequest& request, Frame& out) {
  static const ToneTable tone;
  out.cloud.reset();  // an earlier frame's cloud held only here goes back to the pool, for this one
  const Intrinsics& K = sensor.intrinsics;
  const int W = K.width, H = K.height;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  Scratch& s = scratch();
  s.z.resize(n);
  s.prim.resize(n);
  s.radiance.resize(3 * n);
  s.pdrop.resize(n);
  s.znoisy.resize(n);
  const Mat3 Rc = camera_to_map.linear().cast<float>();
  const Vec3 oc = camera_to_map.translation().cast<float>();

  // ---- Pass 1: geometry and shading.
  const float z_far = beyond_range_depth(sensor);
  trace_shaded(scene, Rc, oc, K, sensor, z_far, s);

  const std::uint64_t seed = request.seed;
  const float fx = static_cast<float>(K.fx);

  // ---- Pass 2: depth as the Kinect measures it.
  // Spatially clustered dropout: a coarse grid of uniforms, bilinearly interpolated, blended
  // with per-pixel noise (holes on dark surfaces come in blobs, not salt and pepper).
  constexpr int kCell = 5;
  const int gw = W / kCell + 2, gh = H / kCell + 2;
  s.field.resize(static_cast<std::size_t>(gw) * gh);
  for (int i = 0; i < gw * gh; ++i) s.field[i] = unit_float(hash3(seed, 0xf1e1d, static_cast<std::uint64_t>(i)));

  // Projector shadow: the projector sits `baseline` to the right of the IR camera; a surface
  // point is in shadow when a point to its right maps to a smaller projector column
  // (u_p = u - f·b/z must increase monotonically along a row for visible points).
  std::vector<std::uint8_t>& shadowed = s.shadowed;
  shadowed.assign(n, 0);
  const float fb_img = fx * static_cast<float>(sensor.baseline);
  if (sensor.projector_shadow) {
    for (int v = 0; v < H; ++v) {
      float min_up = kInf;
      for (int u = W - 1; u >= 0; --u) {
        const float z = s.z[v * W + u];
        const float up = std::isinf(z) ? static_cast<float>(u) : u - fb_img / z;
        if (up > min_up + 0.5f) shadowed[v * W + u] = 1;
        min_up = std::min(min_up, up);
      }
    }
  }

  depth_pass(sensor, W, H, seed, z_far, gw, s);
  const float edge_thr = static_cast<float>(sensor.edge_threshold);
  const float nan = std::numeric_limits<float>::quiet_NaN();

  // ---- Motion blur (rotation about the vertical axis smears the image horizontally).
  const float blur_px = static_cast<float>(std::abs(request.yaw_rate) * sensor.exposure_time) * fx;
  const int blur = sensor.motion_blur ? static_cast<int>(std::lround(blur_px)) : 0;
  if (blur >= 2) {
    const int half = blur / 2;
    s.row.resize(3 * static_cast<std::size_t>(W));
    for (int v = 0; v < H; ++v) {
      float* rad = &s.radiance[3 * static_cast<std::size_t>(v) * W];
      std::copy(rad, rad + 3 * W, s.row.begin());
      for (int u = 0; u < W; ++u) {
        const int a = std::max(0, u - half), b = std::min(W - 1, u - half + blur - 1);
        float acc[3] = {0, 0, 0};
        for (int k = a; k <= b; ++k)
          for (int c = 0; c < 3; ++c) acc[c] += s.row[3 * k + c];
        const float inv = 1.0f / static_cast<float>(b - a + 1);
        for (int c = 0; c < 3; ++c) rad[3 * u + c] = acc[c] * inv;
        // Depth: the pattern smears across a depth jump inside the blur window.
        const int idx = v * W + u;
        if (!std::isnan(s.znoisy[idx])) {
          float lo = kInf, hi = 0.0f;
          for (int k = a; k <= b; ++k) {
            const float z = s.z[v * W + k];
            lo = std::min(lo, z), hi = std::max(hi, z);
          }
          if (hi - lo > edge_thr * s.z[idx]) s.znoisy[idx] = nan;
        }
      }
    }
  }

  // ---- Pass 3: colour camera white balance, exposure, transfer, noise, 8-bit clipping.
  // White balance: the illuminant is estimated as the mean irradiance over the surfaces in view
  // (what a grey-world AWB estimates when the scene's reflectances average to grey), and each
  // channel's gain removes `white_balance` of its deviation from the illuminant's luminance.
  float balance[3] = {1.0f, 1.0f, 1.0f};
  {
    const double* e = s.irradiance;
    const double lum = 0.2126 * e[0] + 0.7152 * e[1] + 0.0722 * e[2];
    if (sensor.white_balance > 0.0 && e[0] > 0.0 && e[1] > 0.0 && e[2] > 0.0)
      for (int c = 0; c < 3; ++c) balance[c] = static_cast<float>(std::pow(lum / e[c], sensor.white_balance));
  }
  // Balanced in the passes that read the radiance, not in a pass of its own.
  double lum_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const float* r = &s.radiance[3 * i];
    const float r0 = balance[0] * r[0], r1 = balance[1] * r[1], r2 = balance[2] * r[2];
    lum_sum += std::min(4.0f, 0.2126f * r0 + 0.7152f * r1 + 0.0722f * r2);
  }
  const double mean_lum = lum_sum / static_cast<double>(n);
  const float gain = sensor.auto_exposure
                         ? static_cast<float>(std::clamp(
                               sensor.exposure_target * scene.light.exposure_bias / std::max(mean_lum, 1e-4), 0.2, 6.0))
                         : static_cast<float>(sensor.exposure);
  const float cn = static_cast<float>(sensor.colour_noise) * 2.449490f;  // triangular noise of std colour_noise

  const std::shared_ptr<Frame::Cloud> cloud = frame_cloud_pool().acquire();
  cloud->width = static_cast<std::uint32_t>(W);
  cloud->height = static_cast<std::uint32_t>(H);
  cloud->is_dense = false;
  cloud->points.reserve(n);
  out.instance_labels.assign(n, 0);
  out.class_labels.assign(n, 0);
  colour_pass(scene, K, seed, gain, balance, cn, tone, s, *cloud, out);
  out.cloud = cloud;
  out.intrinsics = K;
  out.camera_pose = camera_to_map;
  out.has_pose = true;
  out.timestamp = request.timestamp;
}

}  // namespace homesight::io::sim
