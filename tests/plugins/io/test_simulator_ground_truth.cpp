// Ground truth the simulator hands out is consistent with what it rendered: floor pixels lie on
// the floor plane (within the noise model), instance masks are the objects' projections, and the
// offline metadata (distance, viewing angle) agrees with the camera pose.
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

constexpr double kPiTest = 3.14159265358979323846;

double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 2 * kPiTest);
  if (d > kPiTest) d -= 2 * kPiTest;
  if (d < -kPiTest) d += 2 * kPiTest;
  return std::abs(d);
}

}  // namespace

TEST_CASE("pixels labelled floor lie on the floor plane within the noise model") {
  for (const char* preset : {"online", "segmentation"}) {
    SimConfig cfg;
    cfg.preset = preset;
    cfg.seed = 3;
    Simulation sim(cfg);
    for (std::size_t i : {0u, 5u}) {
      Frame f;
      sim.render(i, f);
      std::size_t floor = 0, outside = 0;
      double worst = 0;
      for (std::size_t k = 0; k < f.class_labels.size(); ++k) {
        if (f.class_labels[k] != static_cast<std::uint8_t>(PixelClass::Floor)) continue;
        const auto& p = f.cloud->points[k];
        REQUIRE(std::isfinite(p.z));  // a class other than 0 means valid depth
        const Eigen::Vector3d m = f.camera_pose * Eigen::Vector3d(p.x, p.y, p.z);
        // Axial noise projects onto the map's vertical by at most |ray| / z <= 1.35 here.
        const double bound = 1.35 * 4.0 * 1.425e-3 * p.z * p.z + 1e-3;
        ++floor;
        if (std::abs(m.z()) > bound) ++outside;
        worst = std::max(worst, std::abs(m.z()) / bound);
      }
      MESSAGE(preset << " sample " << i << ": " << floor << " floor pixels, " << outside << " beyond 4 sigma");
      CHECK(floor > 20000);
      CHECK(outside <= floor / 1000 + 5);
    }
  }
}

TEST_CASE("instance masks are exactly the objects' projections") {
  SimConfig cfg;
  cfg.preset = "online";
  cfg.seed = 5;
  Simulation sim(cfg);
  for (std::size_t i : {2u, 9u}) {
    const SamplePlan plan = sim.plan(i);
    const auto scene = sim.scene(plan);
    Frame f;
    sim.render(i, f);
    const Eigen::Isometry3d& T = f.camera_pose;
    const Vec3 o = T.translation().cast<float>();
    const Mat3 R = T.linear().cast<float>();
    int checked = 0, wrong = 0;
    for (int v = 0; v < 480; v += 3) {
      for (int u = 1; u < 640; u += 3) {
        // Independent of the renderer's tiling: brute force over every primitive.
        const Vec3 d = R * Vec3((u - 319.5f) / 525.0f, (v - 239.5f) / 525.0f, 1.0f);
        float best = 1e30f;
        int hit = -1;
        for (std::size_t k = 0; k < scene->prims.size(); ++k) {
          const float t = intersect_world(scene->prims[k], o, d, 1e-4f, best);
          if (t > 0 && t < best) best = t, hit = static_cast<int>(k);
        }
        const int expected = hit >= 0 ? scene->prims[static_cast<std::size_t>(hit)].instance : 0;
        ++checked;
        if (f.instance_labels[static_cast<std::size_t>(v * 640 + u)] != expected) ++wrong;
      }
    }
    CHECK(wrong <= checked / 5000);  // ties between touching parts of one object aside, none
  }
}

TEST_CASE("a box's mask fills the box's projected outline") {
  Scene s;
  Material m;
  m.albedo = Vec3(0.6f, 0.5f, 0.4f);
  const int mat = s.add_material(m);
  const Vec3 centre(0.1f, 0.05f, 2.0f), half(0.3f, 0.2f, 0.25f);
  const Mat3 R = rot_y(0.4f);
  s.add_primitive(Shape::Box, centre, R, half, mat, 8, 3);
  s.finalize();
  Frame f;
  render_frame(s, Eigen::Isometry3d::Identity(), SensorModel{}, RenderRequest{}, f);
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c =
        centre + R * Vec3(k & 1 ? half[0] : -half[0], k & 2 ? half[1] : -half[1], k & 4 ? half[2] : -half[2]);
    const double u = 525.0 * c[0] / c[2] + 319.5, v = 525.0 * c[1] / c[2] + 239.5;
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  int mu0 = 640, mu1 = -1, mv0 = 480, mv1 = -1;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      if (f.instance_labels[static_cast<std::size_t>(v * 640 + u)] == 8)
        mu0 = std::min(mu0, u), mu1 = std::max(mu1, u), mv0 = std::min(mv0, v), mv1 = std::max(mv1, v);
  CHECK(std::abs(mu0 - u0) <= 1.0);
  CHECK(std::abs(mu1 - u1) <= 1.0);
  CHECK(std::abs(mv0 - v0) <= 1.0);
  CHECK(std::abs(mv1 - v1) <= 1.0);
}

TEST_CASE("offline samples: the object is in view and distance and viewing angle match the pose") {
  SimConfig cfg;
  cfg.preset = "offline";
  cfg.objects = 3;
  cfg.per_angle = 3;
  Simulation sim(cfg);
  REQUIRE(sim.size() == 3u * 6u * 3u);
  for (std::size_t i = 0; i < sim.size(); i += 4) {
    const SamplePlan plan = sim.plan(i);
    Frame f;
    sim.render(i, f);
    const ObjectModel& m = library_object(plan.object_id);
    CHECK(f.object_id == plan.object_id);
    CHECK(f.object_label == m.name);
    const PlacedObject& o = plan.objects[0];
    const Eigen::Vector3d centre(o.x + std::cos(o.yaw) * m.centre[0] - std::sin(o.yaw) * m.centre[1],
                                 o.y + std::sin(o.yaw) * m.centre[0] + std::cos(o.yaw) * m.centre[1], m.centre[2]);
    CHECK(f.distance == doctest::Approx((f.camera_pose.translation() - centre).norm()).epsilon(1e-6));
    CHECK(f.distance >= 0.95);
    CHECK(f.distance <= 4.3);
    // The camera seen from the object, in the object's frame, is at the viewing angle.
    const Eigen::Vector3d rel = f.camera_pose.translation() - centre;
    CHECK(angle_diff(std::atan2(rel.y(), rel.x()) - o.yaw, f.viewing_angle) < 1e-6);
    CHECK(angle_diff(f.viewing_angle, plan.angle_index * kPiTest / 3) < 0.1);
    std::size_t mask = 0;
    for (auto k : f.instance_labels) mask += k == plan.object_id + 1;
    CHECK(mask > 500);
  }
}
