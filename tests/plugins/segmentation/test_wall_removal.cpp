// segmentation.wall_removal: Algorithm 2 (thesis §4.3.3).
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

struct WallOut {
  Indices remaining, walls;
};

// Floor removed with the true plane, then walls.
WallOut remove_walls(const Frame& f, const Plane& floor, const std::string& params = "") {
  const Value fv = Value::make(f);
  auto d = run_node("segmentation.distance_filter", {{"frame", fv}});
  auto n = run_node("segmentation.normals", {{"frame", fv}, {"indices", d.get("indices")}});
  auto fl = run_node(
      "segmentation.floor_removal",
      {{"frame", fv}, {"plane", Value::make(floor)}, {"normals", n.get("normals")}, {"indices", d.get("indices")}});
  auto w = run_node("segmentation.wall_removal",
                    {{"frame", fv}, {"indices", fl.get("indices")}, {"plane", fl.get("plane")}}, params);
  return {w.get<Indices>("indices"), w.get<Indices>("walls")};
}

std::size_t with_class(const Frame& f, const Indices& idx, PixelClass c) {
  std::size_t n = 0;
  for (int i : idx.indices) n += f.class_labels[std::size_t(i)] == std::uint8_t(c);
  return n;
}

}  // namespace

TEST_CASE("the back and side walls are removed, the boxes stay") {
  Scene s = room_scene();
  s.side_wall = -0.7;  // seen from 1.15 m on: large enough (> 50,000 points) to count
  const Frame f = render(s);
  const WallOut out = remove_walls(f, floor_plane(s));
  std::size_t side = 0, back = 0, side_removed = 0, back_removed = 0;
  std::vector<char> removed(f.cloud->size(), 0);
  for (int i : out.walls.indices) removed[std::size_t(i)] = 1;
  for (std::size_t i = 0; i < f.class_labels.size(); ++i) {
    const auto& p = (*f.cloud)[i];
    if (f.class_labels[i] != std::uint8_t(PixelClass::Wall) || p.z > 3.0f) continue;
    const bool on_side = std::fabs(p.x + 0.7f) < 1e-3f;
    (on_side ? side : back) += 1;
    (on_side ? side_removed : back_removed) += removed[i];
  }
  MESSAGE("back wall " << back << " px, side wall " << side << " px");
  REQUIRE(side > 60000);
  REQUIRE(back > 50000);
  CHECK(back_removed > back * 95 / 100);
  CHECK(side_removed > side * 95 / 100);
  CHECK(with_class(f, out.walls, PixelClass::Object) < 300);  // box faces flush with nothing
  CHECK(with_class(f, out.remaining, PixelClass::Object) > 20000);
  CHECK(std::is_sorted(out.walls.indices.begin(), out.walls.indices.end()));
}

TEST_CASE("a large object's face in front of the wall is not a wall: the wall is seen behind it") {
  // A wide cabinet 1.2 m ahead, its 2.0 × 1.1 m front a vertical plane of > 50,000 points; the
  // back wall at 3.5 m (past the distance filter) shows around it, and the floor goes on behind.
  Scene s;
  s.back_wall = 3.5;
  s.boxes.push_back({{-1.0, 0.0, 1.2}, {1.0, 1.1, 1.6}});
  const Frame f = render(s);
  std::size_t face = 0;
  for (std::size_t i = 0; i < f.class_labels.size(); ++i) face += f.class_labels[i] == std::uint8_t(PixelClass::Object);
  REQUIRE(face > 100000);
  // Algorithm 2 as printed removes it as a wall...
  CHECK(with_class(f, remove_walls(f, floor_plane(s), "wall_max_behind: 1.0").walls, PixelClass::Object) > face / 2);
  // ... the check keeps it for the object stage.
  const WallOut out = remove_walls(f, floor_plane(s));
  CHECK(with_class(f, out.walls, PixelClass::Object) < face / 100);
  CHECK(with_class(f, out.remaining, PixelClass::Object) > face * 9 / 10);
}

TEST_CASE("a large horizontal plane leaves the temporary cloud but is not removed") {
  Scene s;
  s.pitch = 40.0 * M_PI / 180.0;
  // A wide low platform from behind the camera to 2.5 m: only its top is in view.
  s.boxes.push_back({{-1.2, 0.0, -0.5}, {1.2, 0.5, 2.5}});
  const Frame f = render(s);
  const WallOut out = remove_walls(f, floor_plane(s));
  CHECK(out.walls.indices.empty());
  CHECK(with_class(f, out.remaining, PixelClass::Object) > 50000);
}

TEST_CASE("no walls: nothing is removed") {
  Scene s = room_scene();
  s.back_wall.reset();
  const Frame f = render(s);
  const WallOut out = remove_walls(f, floor_plane(s));
  CHECK(out.walls.indices.empty());
}

TEST_CASE("the size threshold stops the loop: a wall of fewer points stays") {
  Scene s = room_scene();
  const Frame f = render(s);
  CHECK(remove_walls(f, floor_plane(s), "wall_min_points: 1000000").walls.indices.empty());
}

TEST_CASE("the same seed gives the same walls") {
  Scene s = room_scene();
  s.noise = 0.01;
  const Frame f = render(s);
  CHECK(remove_walls(f, floor_plane(s)).walls.indices == remove_walls(f, floor_plane(s)).walls.indices);
}

TEST_CASE("empty input") {
  const Frame f = cloud_frame({}, 0, 0);
  auto w = run_node(
      "segmentation.wall_removal",
      {{"frame", Value::make(f)}, {"indices", Value::make(Indices{})}, {"plane", Value::make(floor_plane(Scene{}))}});
  CHECK(w.get<Indices>("indices").indices.empty());
  CHECK(w.get<Indices>("walls").indices.empty());
}
