// map.align_to_floor: camera poses from an arbitrary world frame re-expressed in a map standing on
// the floor, so multi-view association works on the floor plane.
#include <cmath>

#include "algorithms/floor_map_frame.h"
#include "../fusion/fusion_fixtures.h"
#include "homesight/types/geometry.h"
#include "homesight/types/semantic_map.h"

using namespace homesight;
using namespace homesight::fusiontest;
using homesight::fusion::floor_map_from;

namespace {

// A world frame like SLAM's: the first camera's optical frame (x right, y down, z forward). The
// camera is 1.2 m above the floor, pitched down by `pitch`; this is its floor plane.
Eigen::Vector4d floor_seen(double pitch, double height) {
  // Up in the camera frame: -y rotated by the pitch (looking down tilts up towards -z).
  const Eigen::Vector3d up(0, -std::cos(pitch), -std::sin(pitch));
  return Eigen::Vector4d(up.x(), up.y(), up.z(), height);
}

Eigen::Isometry3d slam_pose(double forward, double yaw) {
  // Moves `forward` along the first camera's z and turns by yaw about its -y (up).
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, -Eigen::Vector3d::UnitY()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(0, 0, forward);
  return t;
}

}  // namespace

TEST_CASE("floor_map_from: the floor becomes z = 0, the camera stands above it, x looks ahead") {
  const double pitch = 0.3, height = 1.2;
  const auto m = floor_map_from(floor_seen(pitch, height), Eigen::Isometry3d::Identity());
  REQUIRE(m);
  // The camera is at height 1.2 above the origin.
  const Eigen::Vector3d cam = *m * Eigen::Vector3d::Zero();
  CHECK(cam.x() == doctest::Approx(0).epsilon(1e-9));
  CHECK(cam.y() == doctest::Approx(0).epsilon(1e-9));
  CHECK(cam.z() == doctest::Approx(height));
  // The optical axis hits the floor at distance h / sin(pitch); in the map that is on +x, z = 0.
  const Eigen::Vector3d hit = *m * (Eigen::Vector3d::UnitZ() * (height / std::sin(pitch)));
  CHECK(hit.z() == doctest::Approx(0).epsilon(1e-9));
  CHECK(hit.x() > 0);
  CHECK(std::abs(hit.y()) < 1e-9);
  // A plane given with its normal away from the camera means the same floor.
  const auto flipped = floor_map_from(-floor_seen(pitch, height), Eigen::Isometry3d::Identity());
  REQUIRE(flipped);
  CHECK((flipped->matrix() - m->matrix()).norm() < 1e-9);
  CHECK_FALSE(floor_map_from(Eigen::Vector4d(0, 0, 0, 1), Eigen::Isometry3d::Identity()));
}

TEST_CASE("map.align_to_floor: the same floor point seen from two poses lands on one map point") {
  NodeHarness h(test::plugin_registry(), "map.align_to_floor");
  const double pitch = 0.25, height = 1.0;
  Plane plane;
  plane.coefficients = floor_seen(pitch, height).cast<float>();
  plane.valid = true;
  // A point on the floor, in world coordinates: below the first camera, then 2 m ahead.
  const Eigen::Vector3d world_point = Eigen::Vector3d(0, std::cos(pitch), std::sin(pitch)) * height +
                                      Eigen::Vector3d(0, -std::sin(pitch), std::cos(pitch)) * 2.0;
  std::vector<Eigen::Vector3d> in_map;
  for (int k = 0; k < 2; ++k) {
    Frame f;
    f.camera_pose = k == 0 ? Eigen::Isometry3d::Identity() : slam_pose(0.8, 0.4);
    f.has_pose = true;
    h.sample(sample("f" + std::to_string(k), "run", k));
    // The second frame sees another plane (a table top, say): the first frame fixed the map.
    Plane p = plane;
    if (k == 1) p.coefficients[3] = 0.3f;
    h.input("frame", Value::make(f)).input("plane", Value::make(p));
    const PortValues out = h.process();
    const Frame& g = out.get<Frame>("frame");
    CHECK(g.has_pose);
    // Where the world point is in this camera, then in the map through the new pose.
    const Eigen::Vector3d in_camera = f.camera_pose.inverse() * world_point;
    in_map.push_back(g.camera_pose * in_camera);
  }
  CHECK((in_map[0] - in_map[1]).norm() < 1e-9);
  CHECK(std::abs(in_map[0].z()) < 1e-6);  // the plane is single precision
  CHECK(in_map[0].x() == doctest::Approx(2.0));
  CHECK(std::abs(in_map[0].y()) < 1e-6);
  const Json r = h.node().report();
  CHECK(r["aligned"] == 2);
  CHECK(r["reference_frame"] == "f0");
}

TEST_CASE("map.align_to_floor: a frame before any floor fails with a clear error") {
  NodeHarness h(test::plugin_registry(), "map.align_to_floor");
  Frame f;
  f.has_pose = true;
  h.sample(sample("f0"));
  h.input("frame", Value::make(f)).input("plane", Value::make(Plane{}));
  CHECK_THROWS_WITH_AS(h.process(), doctest::Contains("no floor seen yet"), Error);
}

TEST_CASE("multiview without scores: candidates are associated, every map object unlabelled") {
  NodeHarness h(test::plugin_registry(), "multiview.position");
  for (int k = 0; k < 3; ++k) {
    const Frame f = posed_frame(0.2 * k, 0, 0);
    Segments segs{candidate_at(f, Eigen::Vector3d(2.0, 0.5, 0.4), 800),
                  candidate_at(f, Eigen::Vector3d(2.0, -1.0, 0.4), 500)};
    h.sample(sample("f" + std::to_string(k), "run", k));
    h.input("frame", Value::make(f)).input("segments", Value::make(segs));
    const PortValues out = h.process();
    const SemanticMap& m = out.get<SemanticMap>("map");
    CHECK(m.objects.size() == 2);
    for (const auto& o : m.objects) CHECK(o.label.empty());
  }
}
