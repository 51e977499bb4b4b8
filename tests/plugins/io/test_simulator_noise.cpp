// The Kinect model's statistics: axial noise on a flat wall follows sigma_z = 1.425e-3 z^2, depth is
// limited to 0.8-4 m, and dark surfaces lose depth (thesis figure 4-7).
#include <cmath>

#include "algorithms/simulator/bvh.h"
#include "algorithms/simulator/geometry.h"
#include "algorithms/simulator/kinect.h"
#include "algorithms/simulator/object_library.h"
#include "algorithms/simulator/presets.h"
#include "algorithms/simulator/room.h"
#include "algorithms/simulator/scene.h"
#include "test_support.h"

using namespace homesight;
using namespace homesight::io::sim;

namespace {

// A camera at the origin looking along +z (the map frame is the optical frame here).
const Eigen::Isometry3d kCamera = Eigen::Isometry3d::Identity();

Scene wall_scene(float distance, const Vec3& albedo) {
  Scene s;
  Material m;
  m.albedo = albedo;
  const int mat = s.add_material(m);
  s.add_primitive(Shape::Box, Vec3(0, 0, distance + 0.05f), Mat3::Identity(), Vec3(6, 6, 0.05f), mat, 1, 2);
  s.light.lamp_position = Vec3(0, 0, 0);
  s.finalize();
  return s;
}

struct Stats {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};

// Depth statistics over the central 200 x 200 pixels.
Stats centre_stats(const Frame& f) {
  Stats st;
  double sum = 0, sum2 = 0;
  for (int v = 140; v < 340; ++v)
    for (int u = 220; u < 420; ++u) {
      const float z = f.cloud->points[static_cast<std::size_t>(v * 640 + u)].z;
      if (!std::isfinite(z)) continue;
      sum += z, sum2 += double(z) * z, ++st.n;
    }
  st.mean = sum / st.n;
  st.sd = std::sqrt(std::max(0.0, sum2 / st.n - st.mean * st.mean));
  return st;
}

}  // namespace

TEST_CASE("axial noise on a flat wall matches sigma_z = 1.425e-3 z^2 within 20% at 1, 2 and 3 m") {
  SensorModel sensor;
  for (double d : {1.0, 2.0, 3.0}) {
    // Several seeds: the quantisation steps sit differently against each wall distance.
    for (std::uint64_t seed : {1u, 2u}) {
      const Scene s = wall_scene(static_cast<float>(d), Vec3(0.8f, 0.8f, 0.8f));
      Frame f;
      RenderRequest req;
      req.seed = seed;
      render_frame(s, kCamera, sensor, req, f);
      const Stats st = centre_stats(f);
      const double model = 1.425e-3 * d * d;
      MESSAGE("wall at " << d << " m: sigma " << st.sd * 1000 << " mm (model " << model * 1000 << " mm), mean "
                         << st.mean << " m over " << st.n << " points");
      REQUIRE(st.n > 35000);  // a white wall facing the camera keeps (almost) all its depth
      CHECK(st.sd == doctest::Approx(model).epsilon(0.2));
      CHECK(st.mean == doctest::Approx(d).epsilon(0.002));
    }
  }
}

TEST_CASE("without noise and quantisation the wall is exact; disparity quantisation alone is 1/8 pixel") {
  SensorModel sensor;
  sensor.noise_coefficient = 0;
  sensor.quantise = false;
  const Scene s = wall_scene(2.0f, Vec3(0.8f, 0.8f, 0.8f));
  Frame f;
  render_frame(s, kCamera, sensor, RenderRequest{}, f);
  const Stats exact = centre_stats(f);
  CHECK(exact.sd < 1e-5);
  CHECK(exact.mean == doctest::Approx(2.0).epsilon(1e-5));
  // Quantised, noiseless: every depth is f*b / (k/8) for an integer k.
  sensor.quantise = true;
  render_frame(s, kCamera, sensor, RenderRequest{}, f);
  const double fb = 580.0 * 0.075;
  const float z = f.cloud->points[240 * 640 + 320].z;
  const double k = fb / z * 8.0;
  CHECK(k == doctest::Approx(std::round(k)).epsilon(1e-4));
}

TEST_CASE("depth outside 0.8-4.0 m is invalid") {
  SensorModel sensor;
  for (float d : {0.5f, 4.5f}) {
    const Scene s = wall_scene(d, Vec3(0.8f, 0.8f, 0.8f));
    Frame f;
    render_frame(s, kCamera, sensor, RenderRequest{}, f);
    std::size_t valid = 0;
    for (const auto& p : f.cloud->points) valid += std::isfinite(p.z);
    CHECK(valid == 0);
    // The class image says "invalid" (0) there, the instance image still shows the wall.
    CHECK(f.class_labels[240 * 640 + 320] == 0);
    CHECK(f.instance_labels[240 * 640 + 320] == 1);
  }
}

TEST_CASE("a black object loses much more depth than a white one") {
  // Two boxes side by side, 2 m away, on a grey wall 3 m away.
  Scene s;
  Material black, white, grey;
  black.albedo = Vec3(0.03f, 0.03f, 0.03f);
  white.albedo = Vec3(0.8f, 0.8f, 0.8f);
  grey.albedo = Vec3(0.5f, 0.5f, 0.5f);
  const int mb = s.add_material(black), mw = s.add_material(white), mg = s.add_material(grey);
  s.add_primitive(Shape::Box, Vec3(-0.4f, 0, 2.0f), rot_y(0.3f), Vec3(0.25f, 0.4f, 0.25f), mb, 1, 3);
  s.add_primitive(Shape::Box, Vec3(0.4f, 0, 2.0f), rot_y(-0.3f), Vec3(0.25f, 0.4f, 0.25f), mw, 2, 3);
  s.add_primitive(Shape::Box, Vec3(0, 0, 3.05f), Mat3::Identity(), Vec3(6, 6, 0.05f), mg, 0, 2);
  s.finalize();
  Frame f;
  RenderRequest req;
  req.seed = 11;
  render_frame(s, kCamera, SensorModel{}, req, f);
  std::size_t pixels[3] = {0, 0, 0}, valid[3] = {0, 0, 0};
  for (std::size_t i = 0; i < f.instance_labels.size(); ++i) {
    const int k = f.instance_labels[i];
    ++pixels[k];
    valid[k] += std::isfinite(f.cloud->points[i].z);
  }
  REQUIRE(pixels[1] > 5000);
  REQUIRE(pixels[2] > 5000);
  const double black_fraction = double(valid[1]) / pixels[1], white_fraction = double(valid[2]) / pixels[2];
  MESSAGE("valid depth: black " << black_fraction << ", white " << white_fraction);
  CHECK(white_fraction > 0.85);
  CHECK(black_fraction < 0.6 * white_fraction);
  CHECK(black_fraction > 0.05);  // incomplete, not gone
}

TEST_CASE("a surface in the projector's shadow has no depth") {
  // A thin post 1 m away in front of a wall 3 m away: the wall just left of the post is shadowed.
  Scene s;
  Material m;
  m.albedo = Vec3(0.8f, 0.8f, 0.8f);
  const int mat = s.add_material(m);
  s.add_primitive(Shape::Box, Vec3(0, 0, 1.0f), Mat3::Identity(), Vec3(0.05f, 1, 0.05f), mat, 1, 3);
  s.add_primitive(Shape::Box, Vec3(0, 0, 3.05f), Mat3::Identity(), Vec3(6, 6, 0.05f), mat, 0, 2);
  s.finalize();
  SensorModel sensor;
  sensor.edge_dropout = 0;
  Frame f;
  render_frame(s, kCamera, sensor, RenderRequest{}, f);
  // Post spans u in [319.5 - 26.25, 319.5 + 26.25]; shadow width f*b*(1/1 - 1/3) ~ 26 px to its left.
  const int row = 240 * 640;
  int shadow = 0;
  for (int u = 260; u < 292; ++u) shadow += !std::isfinite(f.cloud->points[row + u].z);
  int right_side = 0;
  for (int u = 350; u < 380; ++u) right_side += !std::isfinite(f.cloud->points[row + u].z);
  CHECK(shadow >= 20);
  CHECK(right_side == 0);
}

TEST_CASE("auto white balance removes most of a warm light's cast from a grey wall") {
  Scene s = wall_scene(2.0f, Vec3(0.5f, 0.5f, 0.5f));
  s.light.ambient = Vec3(0.2f, 0.15f, 0.1f);
  s.light.lamp_rgb = Vec3(1.0f, 0.75f, 0.5f);  // tungsten-like: red twice the blue
  auto red_over_blue = [&](double white_balance) {
    SensorModel sensor;
    sensor.white_balance = white_balance;
    Frame f;
    RenderRequest req;
    req.seed = 5;
    render_frame(s, kCamera, sensor, req, f);
    double r = 0, b = 0;
    for (int v = 140; v < 340; ++v)
      for (int u = 220; u < 420; ++u) {
        const auto& p = f.cloud->points[static_cast<std::size_t>(v * 640 + u)];
        r += p.r, b += p.b;
      }
    return r / b;
  };
  const double off = red_over_blue(0.0), half = red_over_blue(0.5), on = red_over_blue(1.0);
  MESSAGE("R/B: off " << off << ", 0.5 " << half << ", 1.0 " << on);
  CHECK(off > 1.3);  // the cast, through the camera's gamma
  CHECK(half < off);
  CHECK(on == doctest::Approx(1.0).epsilon(0.03));  // a perfect balance makes grey grey
}
