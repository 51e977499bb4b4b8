// map.walls on synthetic depth frames ray-cast here: a wall, a cabinet against it, a long low
// object (a sofa's back) standing in the room. The piece of wall is dropped; both objects stay.
#include <cmath>
#include <limits>

#include "../fusion/fusion_fixtures.h"
#include "homesight/types/geometry.h"
#include "algorithms/map_walls.h"

using namespace homesight;
using namespace homesight::fusiontest;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// An axis-aligned box in the map (x, y on the floor, z up), with the id its pixels get.
struct Box {
  Eigen::Vector3d lo, hi;
  int id;
};

// The scene: floor z = 0 (id 0), wall x = 3 from y = -3 to 3, 2.5 m high (id 1), a cabinet
// against it (id 2: 0.5 deep, 0.8 wide, 1.0 tall) and a sofa-like block in the room (id 3: 2.0
// long, 0.3 deep, 0.8 tall), its back to the camera.
struct Scene {
  bool wall = true;
  bool side_walls = false;  // y = ±1.5 along x, 2.5 m high (id 4): the top of the view has depth
  std::vector<Box> boxes = {{{2.5, 0.6, 0.0}, {3.0, 1.4, 1.0}, 2}, {{1.6, -1.8, 0.0}, {1.9, -0.2, 0.8}, 3}};
};

// A camera at (x, y, 1 m) in the map looking along yaw, pitched down 15° (the simulator's robot).
Eigen::Isometry3d camera(double x, double y, double yaw) {
  const double pitch = 15.0 * 3.14159265358979 / 180.0;
  const Eigen::Vector3d fwd(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch));
  const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0);
  const Eigen::Vector3d down = fwd.cross(right);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = right, t.linear().col(1) = down, t.linear().col(2) = fwd;
  t.translation() = Eigen::Vector3d(x, y, 1.0);
  return t;
}

// Ray-casts the scene (0.8–4 m, like a Kinect) into an organized frame; `ids` gets each pixel's
// surface (-1: nothing).
Frame render(const Scene& scene, const Eigen::Isometry3d& pose, std::vector<int>& ids) {
  Frame f;
  auto cloud = std::make_shared<Frame::Cloud>(640, 480);
  ids.assign(640 * 480, -1);
  const Intrinsics in;
  const Eigen::Vector3d o = pose.translation();
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d dc((u - in.cx) / in.fx, (v - in.cy) / in.fy, 1.0);
      const Eigen::Vector3d d = pose.linear() * dc;
      double best = std::numeric_limits<double>::infinity();
      int id = -1;
      auto hit = [&](double t, int what) {
        if (t > 1e-6 && t < best) best = t, id = what;
      };
      if (d.z() < 0) hit(-o.z() / d.z(), 0);
      if (scene.wall && std::abs(d.x()) > 1e-12) {
        const double t = (3.0 - o.x()) / d.x();
        const Eigen::Vector3d p = o + t * d;
        if (std::abs(p.y()) <= 3.0 && p.z() >= 0 && p.z() <= 2.5) hit(t, 1);
      }
      if (scene.side_walls && std::abs(d.y()) > 1e-12)
        for (double y : {-1.5, 1.5}) {
          const double t = (y - o.y()) / d.y();
          const Eigen::Vector3d p = o + t * d;
          if (p.x() >= 0 && p.x() <= 6 && p.z() >= 0 && p.z() <= 2.5) hit(t, 4);
        }
      for (const Box& b : scene.boxes) {
        double t0 = 0, t1 = std::numeric_limits<double>::infinity();
        bool ok = true;
        for (int a = 0; a < 3 && ok; ++a) {
          if (std::abs(d[a]) < 1e-12) {
            ok = o[a] >= b.lo[a] && o[a] <= b.hi[a];
            continue;
          }
          double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta), t1 = std::min(t1, tb);
          ok = t0 <= t1;
        }
        if (ok) hit(t0, b.id);
      }
      auto& pt = cloud->at(u, v);
      pt.r = pt.g = pt.b = 128;
      const double z = best * dc.z();
      if (id < 0 || z < 0.8 || z > 4.0) {
        pt.x = pt.y = pt.z = kNaN;
        continue;
      }
      const Eigen::Vector3d p = best * dc;
      pt.x = float(p.x()), pt.y = float(p.y()), pt.z = float(p.z());
      ids[std::size_t(v * 640 + u)] = id;
    }
  f.cloud = cloud;
  return f;
}

// The floor in the camera frame: n·p + d = height, n towards the camera.
Plane floor_plane(const Eigen::Isometry3d& pose) {
  Plane p;
  const Eigen::Vector3d n = pose.linear().transpose() * Eigen::Vector3d::UnitZ();
  p.coefficients = Eigen::Vector4f(float(n.x()), float(n.y()), float(n.z()), float(pose.translation().z()));
  p.valid = true;
  return p;
}

// Candidates: a piece of the wall (its pixels with map y in [-1, 0.3], above 0.3 m: what
// per-frame wall removal left), the cabinet, the sofa. Order: wall piece, cabinet, sofa.
Segments candidates(const Frame& f, const Eigen::Isometry3d& pose, const std::vector<int>& ids) {
  Segments segs(3);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto& pt = f.cloud->points[i];
    if (ids[i] < 1) continue;
    const Eigen::Vector3d m = pose * Eigen::Vector3d(pt.x, pt.y, pt.z);
    if (ids[i] == 1 && m.y() >= -1.0 && m.y() <= 0.3 && m.z() > 0.3) segs[0].indices.push_back(int(i));
    if (ids[i] == 2) segs[1].indices.push_back(int(i));
    if (ids[i] == 3) segs[2].indices.push_back(int(i));
  }
  for (Segment& s : segs) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int i : s.indices) c += f.cloud->points[std::size_t(i)].getVector3fMap().cast<double>();
    s.centroid = (c / double(std::max<std::size_t>(1, s.indices.size()))).cast<float>();
  }
  return segs;
}

std::size_t size_of(const Segments& s, std::size_t k) { return s[k].indices.size(); }

}  // namespace

TEST_CASE("map.walls, one frame without a pose: the wall piece is dropped, the cabinet and the sofa stay") {
  NodeHarness h(test::plugin_registry(), "map.walls");
  const Eigen::Isometry3d pose = camera(0.0, 0.0, 0.0);
  std::vector<int> ids;
  const Frame f = render(Scene{}, pose, ids);  // has_pose false: the camera frame is the map
  const Segments segs = candidates(f, pose, ids);
  REQUIRE(size_of(segs, 0) > 1000);
  REQUIRE(size_of(segs, 1) > 1000);
  REQUIRE(size_of(segs, 2) > 1000);
  h.sample(sample("scan", ""));
  h.input("frame", Value::make(f)).input("segments", Value::make(segs)).input("plane", Value::make(floor_plane(pose)));
  const PortValues out = h.process();
  const Segments& kept = out.get<Segments>("segments");
  const Segments& dropped = out.get<Segments>("dropped");
  REQUIRE(kept.size() == 2);
  REQUIRE(dropped.size() == 1);
  CHECK(dropped[0].indices == segs[0].indices);
  CHECK(kept[0].indices == segs[1].indices);  // the input order is kept
  CHECK(kept[1].indices == segs[2].indices);
  // One wall, on the wall's line: 3 m ahead of the camera in its floor-level frame.
  const auto& walls = out.get<fusion::MapWalls>("walls");
  REQUIRE(walls.walls.size() == 1);
  const fusion::MapWall& w = walls.walls[0];
  CHECK(w.length > 2.0);
  for (const Eigen::Vector3d& end : {w.a, w.b}) {
    const Eigen::Vector3d m = pose * end;  // camera frame -> the scene's map
    CHECK(std::abs(m.x() - 3.0) < 0.1);
    CHECK(std::abs(m.z()) < 0.05);  // on the floor
  }
  const Json r = h.node().report();
  CHECK(r["candidates"] == 3);
  CHECK(r["dropped"] == 1);
  CHECK(r["by_map"]["scan"]["walls"].size() == 1);
}

TEST_CASE("map.walls, a posed sequence in a z-up map: walls accumulate, drops as in one frame") {
  NodeHarness h(test::plugin_registry(), "map.walls");
  std::size_t dropped_wall = 0, kept_objects = 0, frames = 0;
  for (const auto& [x, y, yaw] :
       std::vector<std::tuple<double, double, double>>{{0.0, 0.0, 0.0}, {0.3, -0.4, 0.15}, {0.5, 0.5, -0.2}}) {
    const Eigen::Isometry3d pose = camera(x, y, yaw);
    std::vector<int> ids;
    Frame f = render(Scene{}, pose, ids);
    f.camera_pose = pose;
    f.has_pose = true;
    const Segments segs = candidates(f, pose, ids);
    h.sample(sample("f" + std::to_string(frames), "run", int(frames)));
    ++frames;
    // plane unconnected: the map frame is the pose's (z up, floor at z = 0)
    h.input("frame", Value::make(f)).input("segments", Value::make(segs));
    const PortValues out = h.process();
    const Segments& dropped = out.get<Segments>("dropped");
    dropped_wall += dropped.size() == 1 && dropped[0].indices == segs[0].indices;
    kept_objects += out.get<Segments>("segments").size() == 2;
    const auto& walls = out.get<fusion::MapWalls>("walls");
    REQUIRE(walls.walls.size() == 1);
    for (const Eigen::Vector3d& end : {walls.walls[0].a, walls.walls[0].b}) CHECK(std::abs(end.x() - 3.0) < 0.1);
  }
  CHECK(dropped_wall == 3);
  CHECK(kept_objects == 3);
  const Json r = h.node().report();
  CHECK(r["maps"] == 1);
  CHECK(r["by_map"]["run"]["frames"] == 3);
}

TEST_CASE("map.walls: a long low object with nothing seen behind it is no wall (its top was seen)") {
  // Without the wall ahead, nothing lies behind the sofa's back (0.12 m thick) within the sensor's
  // range: only its top, seen from above, tells it from a wall. (The walls at the sides reach the
  // top of the image, as a room's do.)
  Scene scene;
  scene.wall = false;
  scene.side_walls = true;
  scene.boxes = {{{1.6, -1.0, 0.0}, {1.72, 1.0, 0.8}, 3}};
  const Eigen::Isometry3d pose = camera(0.0, 0.0, 0.0);
  std::vector<int> ids;
  const Frame f = render(scene, pose, ids);
  Segments segs(1);
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == 3) segs[0].indices.push_back(int(i));
  REQUIRE(segs[0].indices.size() > 1000);
  NodeHarness h(test::plugin_registry(), "map.walls");
  h.sample(sample("scan", ""));
  h.input("frame", Value::make(f)).input("segments", Value::make(segs)).input("plane", Value::make(floor_plane(pose)));
  // walls on the sofa's line (x = 1.6 in the scene's map)
  auto across = [&](const fusion::MapWalls& w) {
    int n = 0;
    for (const fusion::MapWall& m : w.walls)
      n += std::abs((pose * m.a).x() - 1.6) < 0.2 && std::abs((pose * m.b).x() - 1.6) < 0.2;
    return n;
  };
  const PortValues out = h.process();
  CHECK(out.get<Segments>("segments").size() == 1);
  CHECK(across(out.get<fusion::MapWalls>("walls")) == 0);
  // The same block taller than the view (a cupboard) is taken for a wall: clutter, fine to drop.
  scene.boxes[0].hi.z() = 2.4;
  const Frame g = render(scene, pose, ids);
  Segments tall(1);
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == 3) tall[0].indices.push_back(int(i));
  h.sample(sample("tall", ""));
  h.input("frame", Value::make(g)).input("segments", Value::make(tall)).input("plane", Value::make(floor_plane(pose)));
  const PortValues out2 = h.process();
  CHECK(across(out2.get<fusion::MapWalls>("walls")) == 1);
}

TEST_CASE("map.walls: no floor yet passes the candidates through; bad parameters and indices are errors") {
  NodeHarness h(test::plugin_registry(), "map.walls");
  const Eigen::Isometry3d pose = camera(0.0, 0.0, 0.0);
  std::vector<int> ids;
  const Frame f = render(Scene{}, pose, ids);
  const Segments segs = candidates(f, pose, ids);
  h.sample(sample("scan", ""));
  h.input("frame", Value::make(f)).input("segments", Value::make(segs)).input("plane", Value::make(Plane{}));
  const PortValues out = h.process();
  CHECK(out.get<Segments>("segments").size() == 3);
  CHECK(h.node().report()["frames_without_floor"] == 1);

  Segments bad(1);
  bad[0].indices = {640 * 480};
  h.sample(sample("bad", ""));
  h.input("frame", Value::make(f)).input("segments", Value::make(bad)).input("plane", Value::make(floor_plane(pose)));
  CHECK_THROWS_WITH_AS(h.process(), doctest::Contains("outside the frame"), Error);

  CHECK_THROWS_WITH_AS(NodeHarness(test::plugin_registry(), "map.walls", "min_height: 3.0"),
                       doctest::Contains("min_height"), Error);
}

TEST_CASE("WallMap: a straight run shorter than min_length or with a long gap is no wall") {
  fusion::WallMapConfig cfg;
  cfg.min_hits = 1;
  // Cells along x from 0 to `length` at y = 2, one point each and 1 m high; nothing behind them.
  auto walls_of = [&](double length, double gap_at, double gap) {
    fusion::WallMap m(cfg);
    for (double x = 0.025; x < length; x += 0.05)
      if (x < gap_at || x > gap_at + gap) m.add_point(x, 2.025, 1.0);
    m.commit();
    return m.walls();
  };
  CHECK(walls_of(2.0, 10, 0).size() == 1);
  CHECK(walls_of(2.0, 10, 0)[0].length() == doctest::Approx(2.0).epsilon(0.03));
  CHECK(walls_of(1.0, 10, 0).empty());         // min_length is 1.2 m
  CHECK(walls_of(2.0, 0.9, 0.2).size() == 1);  // a gap within max_gap (0.3 m)
  CHECK(walls_of(2.0, 0.9, 0.5).empty());      // two runs of ~0.9 m
  // Something seen all along behind it: the edge of a large object, not a wall.
  fusion::WallMap m(cfg);
  for (double x = 0.025; x < 2.0; x += 0.05) {
    m.add_point(x, 2.025, 1.0);
    m.add_point(x, 2.275, 0.0);  // floor seen 0.25 m beyond
    m.add_point(x, 1.775, 0.0);  // and in front
  }
  m.commit();
  CHECK(m.walls().empty());
}
