// The simulator's ray caster: exact primitive intersections, the BVH against brute force, the
// tiled frustum traversal against per-ray casting, and the camera mount.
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

Primitive make(Shape s, const Vec3& t, const Vec3& size, const Mat3& R = Mat3::Identity()) {
  Primitive p;
  p.shape = s;
  p.t = t;
  p.size = size;
  p.R = R;
  return p;
}

int brute_force(const std::vector<Primitive>& prims, const Vec3& o, const Vec3& d, float& t) {
  int best = -1;
  t = 1e30f;
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const float tt = intersect_world(prims[i], o, d, 1e-6f, t);
    if (tt > 0 && tt < t) t = tt, best = static_cast<int>(i);
  }
  return best;
}

}  // namespace

TEST_CASE("box, cylinder, cone and ellipsoid intersections are exact") {
  const Vec3 o(0, 0, 0), d(1, 0, 0);
  // A box 2 m away, 0.5 m deep: entered at x = 1.75.
  CHECK(intersect_world(make(Shape::Box, {2, 0, 0}, {0.25f, 1, 1}), o, d, 1e-6f, 100) == doctest::Approx(1.75));
  // Missing it: the ray passes above.
  CHECK(intersect_world(make(Shape::Box, {2, 0, 2}, {0.25f, 1, 0.5f}), o, d, 1e-6f, 100) < 0);
  // A vertical cylinder of radius 0.5 at x = 3.
  CHECK(intersect_world(make(Shape::Cylinder, {3, 0, 0}, {0.5f, 0.5f, 1}), o, d, 1e-6f, 100) == doctest::Approx(2.5));
  // A cone: radius 0.5 at the bottom (z = -1), 0.1 at the top (z = 1); at z = 0 the radius is 0.3.
  CHECK(intersect_world(make(Shape::Cylinder, {3, 0, 0}, {0.5f, 0.1f, 1}), o, d, 1e-6f, 100) == doctest::Approx(2.7));
  // Its top cap seen from above: a ray down at x = 3 hits z = 1.
  CHECK(intersect_world(make(Shape::Cylinder, {3, 0, 0}, {0.5f, 0.1f, 1}), Vec3(3, 0, 5), Vec3(0, 0, -1), 1e-6f, 100) ==
        doctest::Approx(4.0));
  // An ellipsoid with radius 0.4 along x at x = 2.
  CHECK(intersect_world(make(Shape::Ellipsoid, {2, 0, 0}, {0.4f, 1, 2}), o, d, 1e-6f, 100) == doctest::Approx(1.6));
  // Rotated box: 45 degrees about z, half extents 0.5: the corner faces the ray at 2 - 0.5*sqrt(2).
  CHECK(intersect_world(make(Shape::Box, {2, 0, 0}, {0.5f, 0.5f, 0.5f}, rot_z(0.785398163f)), o, d, 1e-6f, 100) ==
        doctest::Approx(2 - 0.70710678).epsilon(1e-4));
  // Normals.
  CHECK(local_normal(Shape::Box, {0.25f, 1, 1}, Vec3(-0.25f, 0.3f, 0.1f)).isApprox(Vec3(-1, 0, 0)));
  CHECK(local_normal(Shape::Cylinder, {0.5f, 0.5f, 1}, Vec3(-0.5f, 0, 0.2f)).isApprox(Vec3(-1, 0, 0)));
  CHECK(local_normal(Shape::Ellipsoid, {0.4f, 1, 2}, Vec3(-0.4f, 0, 0)).isApprox(Vec3(-1, 0, 0)));
}

TEST_CASE("the BVH finds the same nearest hit as brute force") {
  Rng rng(42);
  std::vector<Primitive> prims;
  std::vector<Box3> bounds;
  for (int i = 0; i < 300; ++i) {
    const Shape s = static_cast<Shape>(rng.integer(0, 2));
    const Vec3 t(static_cast<float>(rng.uniform(-5, 5)), static_cast<float>(rng.uniform(-5, 5)),
                 static_cast<float>(rng.uniform(-5, 5)));
    const Vec3 size(static_cast<float>(rng.uniform(0.05, 0.6)), static_cast<float>(rng.uniform(0.05, 0.6)),
                    static_cast<float>(rng.uniform(0.05, 0.6)));
    prims.push_back(
        make(s, t, size, rot_z(static_cast<float>(rng.uniform(0, 3))) * rot_x(static_cast<float>(rng.uniform(0, 3)))));
    bounds.push_back(world_bounds(prims.back()));
  }
  Bvh bvh;
  bvh.build(bounds);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 o(static_cast<float>(rng.uniform(-8, 8)), static_cast<float>(rng.uniform(-8, 8)), 8.0f);
    const Vec3 d =
        (Vec3(static_cast<float>(rng.uniform(-4, 4)), static_cast<float>(rng.uniform(-4, 4)), 0) - o).normalized();
    float tb, tf;
    const int a = bvh.closest_hit(prims, o, d, 1e30f, tb);
    const int b = brute_force(prims, o, d, tf);
    REQUIRE(a == b);
    if (a >= 0) {
      ++hits;
      CHECK(tb == doctest::Approx(tf));
    }
  }
  CHECK(hits > 200);  // the rays did meet things
}

TEST_CASE("tiled frustum ray casting agrees with one ray per pixel") {
  SimConfig cfg;
  cfg.preset = "segmentation";
  Simulation sim(cfg);
  for (std::size_t i : {0u, 3u}) {
    const SamplePlan plan = sim.plan(i);
    const auto scene = sim.scene(plan);
    const Eigen::Isometry3d cam = sim.camera(plan);
    std::vector<float> z;
    std::vector<int> prim;
    cast_depth(*scene, cam, Intrinsics{}, z, prim);
    const Vec3 o = cam.translation().cast<float>();
    const Mat3 R = cam.linear().cast<float>();
    int checked = 0, mismatches = 0;
    for (int v = 1; v < 480; v += 7) {
      for (int u = 2; u < 640; u += 9) {
        const Vec3 dc((u - 319.5f) / 525.0f, (v - 239.5f) / 525.0f, 1.0f);
        float t;
        const int b = scene->bvh().closest_hit(scene->prims, o, R * dc, 1e30f, t);
        ++checked;
        if (b != prim[v * 640 + u]) {
          ++mismatches;  // only ties between touching primitives may differ
          CHECK(t == doctest::Approx(z[v * 640 + u]).epsilon(5e-4));
        } else if (b >= 0) {
          CHECK(t == doctest::Approx(z[v * 640 + u]).epsilon(5e-4));  // float rounding differs
        }
      }
    }
    CHECK(mismatches <= checked / 200);
  }
}

TEST_CASE("the camera is 1 m above the floor, pitched down 15 degrees, looking along the robot's heading") {
  const Eigen::Isometry3d T = camera_pose(2.0, 3.0, 0.5);
  CHECK(T.translation().isApprox(Eigen::Vector3d(2, 3, 1.0)));
  const Eigen::Vector3d forward = T.linear().col(2), right = T.linear().col(0), down = T.linear().col(1);
  CHECK(std::asin(-forward.z()) == doctest::Approx(15.0 * M_PI / 180));
  CHECK(std::atan2(forward.y(), forward.x()) == doctest::Approx(0.5));
  CHECK(right.z() == doctest::Approx(0.0));
  CHECK(down.z() < 0);
  CHECK(T.linear().determinant() == doctest::Approx(1.0));
}
