// segmentation.distance_filter (thesis §4.3.2).
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {
pcl::PointXYZRGBA at(float x, float y, float z) {
  pcl::PointXYZRGBA p;
  p.x = x, p.y = y, p.z = z;
  return p;
}
Indices filter(const Frame& f, const std::string& params = "") {
  return run_node("segmentation.distance_filter", {{"frame", Value::make(f)}}, params).get<Indices>("indices");
}
}  // namespace

TEST_CASE("keeps measured points up to max_distance along z, in index order") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Frame f = cloud_frame(
      {at(0, 0, 1), at(0, 0, 3.0f), at(0, 0, 3.01f), at(nan, nan, nan), at(5, 0, 2.9f), at(0, 0, 0.5f)}, 3, 2);
  CHECK(filter(f).indices == std::vector<int>{0, 1, 4, 5});
  CHECK(filter(f, "max_distance: 1.0").indices == std::vector<int>{0, 5});
}

TEST_CASE("the default is Table 4.1's 3 m, and the doc says so") {
  const auto& c = registry().find_node("segmentation.distance_filter")->contract;
  const ParamSpec* p = c.find_param("max_distance");
  REQUIRE(p);
  CHECK(p->default_value.get<double>() == doctest::Approx(3.0));
  CHECK(p->doc.find("Table 4.1") != std::string::npos);
  CHECK(p->unit == "m");
}

TEST_CASE("empty and all-NaN clouds give no points; a frame without a cloud is refused") {
  CHECK(filter(cloud_frame({}, 0, 0)).indices.empty());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(filter(cloud_frame(std::vector<pcl::PointXYZRGBA>(12, at(nan, nan, nan)), 4, 3)).indices.empty());
  CHECK_THROWS_WITH_AS(filter(Frame{}), doctest::Contains("no point cloud"), Error);
}

TEST_CASE("a negative range is refused at configuration") {
  CHECK_THROWS_AS(
      run_node("segmentation.distance_filter", {{"frame", Value::make(cloud_frame({}, 0, 0))}}, "max_distance: -1"),
      ConfigErrors);
}

TEST_CASE("the simulator-like room: the far part of the floor is out of range") {
  Scene s;
  s.pitch = 5.0 * M_PI / 180.0;  // looks far
  const Frame f = render(s);
  const Indices in = filter(f);
  std::size_t finite = 0;
  for (const auto& p : f.cloud->points) finite += std::isfinite(p.z);
  CHECK(in.indices.size() < finite);
  for (int i : in.indices) CHECK_LE((*f.cloud)[std::size_t(i)].z, 3.0f);
}
