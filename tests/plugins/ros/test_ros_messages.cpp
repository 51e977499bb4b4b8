// The messages homesight ros publishes, built from pipeline values without a master: the
// conventions docs/ros.md documents (namespaces, ids, frames, what pose, scale and text carry).
#include "ros_test_util.h"
#include "test_support.h"

#ifndef HOMESIGHT_WITH_ROS
TEST_CASE("homesight ros messages (skipped: built without ROS 1)") {
  MESSAGE("ROS 1 packages were not found at configure time; scripts/setup.sh installs them. Skipping the ROS tests.");
}
#else
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>

#include "algorithms/live/messages.h"

using namespace homesight;
using visualization_msgs::Marker;

namespace {

// A 4x1 cloud: two candidates of two points each, the second with a NaN point.
Frame tiny_frame() {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZRGBA> >();
  auto add = [&](float x, float y, float z) {
    pcl::PointXYZRGBA p;
    p.x = x, p.y = y, p.z = z;
    cloud->push_back(p);
  };
  add(0, 0, 1), add(1, 2, 3), add(5, 5, 5), add(NAN, NAN, NAN);
  Frame f;
  f.cloud = cloud;
  return f;
}

Segments two_segments() {
  Segments s(3);
  s[0].indices = {0, 1};
  s[0].centroid = Eigen::Vector3f(0.5f, 1, 2);
  s[1].indices = {2, 3};
  s[1].centroid = Eigen::Vector3f(5, 5, 5);
  s[2].indices = {0};  // a part of candidate 0 (partial views): not a candidate
  s[2].part_of = 0;
  return s;
}

std_msgs::Header header(const std::string& frame) {
  std_msgs::Header h;
  h.frame_id = frame;
  h.stamp = ros::Time(1000, 500);
  return h;
}

}  // namespace

TEST_CASE("objects: a DELETEALL, then per candidate a box and a label with its score at the centroid") {
  Detections dets(1);
  dets[0].segment = 1;
  dets[0].label = "chair";
  dets[0].confidence = 0.8765f;
  const auto a = rosio::object_markers(tiny_frame(), two_segments(), &dets, header("camera"));
  REQUIRE(a.markers.size() == 5);
  CHECK(a.markers[0].action == Marker::DELETEALL);
  const Marker& box0 = a.markers[1];
  CHECK(box0.ns == rosio::kObjectBoxes);
  CHECK(box0.id == 0);
  CHECK(box0.type == Marker::CUBE);
  CHECK(box0.header.frame_id == "camera");
  CHECK(box0.header.stamp == ros::Time(1000, 500));
  // The axis-aligned box of (0,0,1) and (1,2,3).
  CHECK(box0.pose.position.x == doctest::Approx(0.5));
  CHECK(box0.pose.position.y == doctest::Approx(1.0));
  CHECK(box0.pose.position.z == doctest::Approx(2.0));
  CHECK(box0.scale.x == doctest::Approx(1.0));
  CHECK(box0.scale.y == doctest::Approx(2.0));
  CHECK(box0.scale.z == doctest::Approx(2.0));
  CHECK(box0.text == "unknown");
  const Marker& text0 = a.markers[2];
  CHECK(text0.ns == rosio::kObjectLabels);
  CHECK(text0.type == Marker::TEXT_VIEW_FACING);
  CHECK(text0.text == "unknown 0.000");
  const Marker& box1 = a.markers[3];
  CHECK(box1.id == 1);
  CHECK(box1.text == "chair");
  // One valid point: a box of the minimum size around it.
  CHECK(box1.pose.position.x == doctest::Approx(5.0));
  CHECK(box1.scale.x == doctest::Approx(0.01));
  const Marker& text1 = a.markers[4];
  CHECK(text1.text == "chair 0.877");
  CHECK(text1.pose.position.x == doctest::Approx(5.0));
  // The same colour for a label in every frame.
  const auto again = rosio::object_markers(tiny_frame(), two_segments(), &dets, header("camera"));
  CHECK(again.markers[3].color.r == box1.color.r);
  CHECK(again.markers[3].color.g == box1.color.g);
}

TEST_CASE("markers: the map's objects as spheres with 'LABEL (N views)' above them") {
  SemanticMap map;
  map.objects.resize(2);
  map.objects[0].id = 3, map.objects[0].label = "sofa", map.objects[0].views = 4;
  map.objects[0].position = Eigen::Vector3d(1, 2, 0.5);
  map.objects[1].id = 7, map.objects[1].views = 1;
  const auto a = rosio::map_markers(map, header("world"));
  REQUIRE(a.markers.size() == 5);
  CHECK(a.markers[0].action == Marker::DELETEALL);
  CHECK(a.markers[1].ns == rosio::kMapObjects);
  CHECK(a.markers[1].type == Marker::SPHERE);
  CHECK(a.markers[1].id == 3);
  CHECK(a.markers[1].header.frame_id == "world");
  CHECK(a.markers[1].pose.position.y == doctest::Approx(2.0));
  CHECK(a.markers[2].ns == rosio::kMapLabels);
  CHECK(a.markers[2].text == "sofa (4 views)");
  CHECK(a.markers[2].pose.position.z == doctest::Approx(0.8));
  CHECK(a.markers[4].text == "unknown (1 view)");
  CHECK(rosio::map_markers(SemanticMap(), header("world")).markers.size() == 1);
}

TEST_CASE("segments: the candidates' points as a coloured PointCloud2") {
  const auto msg = rosio::segments_cloud(tiny_frame(), two_segments(), nullptr, header("camera"));
  CHECK(msg.header.frame_id == "camera");
  pcl::PointCloud<pcl::PointXYZRGB> back;
  pcl::fromROSMsg(msg, back);
  REQUIRE(back.size() == 4);  // the part_of segment adds nothing
  CHECK(back[1].x == doctest::Approx(1.0f));
  CHECK(back[0].rgb == back[1].rgb);  // one colour per candidate
}
#endif
