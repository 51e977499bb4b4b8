// segmentation.floor_removal: Algorithm 1 (thesis §4.3.3).
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

struct FloorOut {
  Indices remaining, floor;
  Plane plane;
  Json report;
};

FloorOut remove_floor(const Frame& f, const Plane& calibrated, const std::string& params = "") {
  const Value fv = Value::make(f);
  auto d = run_node("segmentation.distance_filter", {{"frame", fv}});
  auto n = run_node("segmentation.normals", {{"frame", fv}, {"indices", d.get("indices")}});
  NodeHarness h(registry(), "segmentation.floor_removal", params);
  h.input("frame", fv)
      .input("plane", Value::make(calibrated))
      .input("normals", n.get("normals"))
      .input("indices", d.get("indices"));
  auto out = h.process();
  return {out.get<Indices>("indices"), out.get<Indices>("floor"), out.get<Plane>("plane"), h.node().report()};
}

Plane tilted(const Plane& p, double radians, float shift) {
  Plane q = p;
  const Eigen::AngleAxisf rot(float(radians), Eigen::Vector3f::UnitX());
  q.coefficients.head<3>() = rot * p.coefficients.head<3>();
  q.coefficients[3] += shift;
  return q;
}

}  // namespace

TEST_CASE("a slightly wrong calibration is corrected by PCA over the visible floor") {
  const Scene s = room_scene();
  const Frame f = render(s);
  const Plane truth = floor_plane(s);
  const FloorOut out = remove_floor(f, tilted(truth, 0.01, 0.02f));
  CHECK(out.plane.valid);
  CHECK((out.plane.coefficients - truth.coefficients).norm() < 2e-3f);
  CHECK(out.report["warnings"].empty());
  // Every floor pixel is floor; nothing of the boxes (their bottom 3.5 cm aside) or the wall is.
  std::size_t floor_truth = 0, wrong = 0;
  for (std::size_t i = 0; i < f.class_labels.size(); ++i)
    floor_truth += f.class_labels[i] == std::uint8_t(PixelClass::Floor) && (*f.cloud)[i].z <= 3.0f;
  for (int i : out.floor.indices) wrong += f.class_labels[std::size_t(i)] == std::uint8_t(PixelClass::Wall);
  CHECK(out.floor.indices.size() >= floor_truth);
  CHECK(wrong < 6000);  // the wall's bottom 3.5 cm: ~7 rows at 2.5 m
}

TEST_CASE("no floor visible: the calibrated plane is kept, and the report says so") {
  Scene s;
  s.pitch = -5.0 * M_PI / 180.0;  // looking up a little at a wall 1.5 m away: no floor in view
  s.back_wall = 1.5;
  const Frame f = render(s);
  const Plane calibrated = floor_plane(s);
  const FloorOut out = remove_floor(f, calibrated);
  CHECK(out.plane.valid);
  CHECK(out.plane.coefficients == calibrated.coefficients);
  REQUIRE(out.report["warnings"].size() == 1);
  CHECK(out.report["warnings"][0]["message"].get<std::string>().find("calibrated plane was used") != std::string::npos);
  CHECK(out.floor.indices.empty());
}

TEST_CASE("the PCA needs more than floor_min_points agreeing points") {
  const Scene s = room_scene();
  const Frame f = render(s);
  const Plane off = tilted(floor_plane(s), 0.01, 0.0f);
  CHECK(remove_floor(f, off).plane.coefficients != off.coefficients);
  CHECK(remove_floor(f, off, "floor_min_points: 10000000").plane.coefficients == off.coefficients);
}

TEST_CASE("points below the floor are floor, points above max_height are removed") {
  Scene s;
  s.pitch = -10.0 * M_PI / 180.0;  // looking up a little, at a very tall box
  s.boxes.push_back({{-0.2, 0.0, 2.0}, {0.2, 2.6, 2.2}});
  const Frame f = render(s);
  const FloorOut out = remove_floor(f, floor_plane(s));
  std::size_t high_truth = 0;
  for (std::size_t i = 0; i < f.cloud->size(); ++i) {
    const auto& p = (*f.cloud)[i];
    if (std::isfinite(p.z) && p.z <= 3.0f && floor_plane(s).coefficients.dot(p.getVector4fMap()) > 2.0f + 0.01f)
      ++high_truth;
  }
  REQUIRE(high_truth > 500);
  std::size_t high_left = 0;
  for (int i : out.remaining.indices)
    high_left += floor_plane(s).coefficients.dot((*f.cloud)[std::size_t(i)].getVector4fMap()) > 2.01f;
  CHECK(high_left == 0);

  // A point 10 cm below the floor plane is floor.
  Frame g = render(Scene{});
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(*g.cloud);
  auto& p = (*cloud)(320, 400);
  const Eigen::Vector3f n = floor_plane(Scene{}).coefficients.head<3>();
  p.getVector3fMap() -= 0.1f * n;
  g.cloud = cloud;
  const FloorOut below = remove_floor(g, floor_plane(Scene{}));
  CHECK(std::binary_search(below.floor.indices.begin(), below.floor.indices.end(), 400 * 640 + 320));
}

TEST_CASE("an invalid floor plane skips floor removal with a warning") {
  const Frame f = render(room_scene());
  const FloorOut out = remove_floor(f, Plane{});
  CHECK_FALSE(out.plane.valid);
  CHECK(out.floor.indices.empty());
  REQUIRE(out.report["warnings"].size() == 1);
  CHECK(out.report["warnings"][0]["message"].get<std::string>().find("no floor plane") != std::string::npos);
}

TEST_CASE("normals of another frame are refused") {
  const Frame f = render(Scene{});
  const Frame small = cloud_frame(std::vector<pcl::PointXYZRGBA>(4), 2, 2);
  auto n = run_node("segmentation.normals", {{"frame", Value::make(small)}});
  CHECK_THROWS_WITH_AS(run_node("segmentation.floor_removal", {{"frame", Value::make(f)},
                                                               {"plane", Value::make(floor_plane(Scene{}))},
                                                               {"normals", n.get("normals")}}),
                       doctest::Contains("do not match"), Error);
}
