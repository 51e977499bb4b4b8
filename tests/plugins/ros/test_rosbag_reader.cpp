// ros.bag on a bag written from the five posed slambook views: the same frames and poses as
// io.rgbd reading the folder, depth in mm and in metres, colour and depth out of step within the
// tolerance, frame_step / start / duration, and errors naming the topic and stamp.
#include "ros_test_util.h"
#include "test_support.h"

#ifndef HOMESIGHT_WITH_ROS
TEST_CASE("ros.bag (skipped: built without ROS 1)") {
  MESSAGE("ROS 1 packages were not found at configure time; scripts/setup.sh installs them. Skipping the ROS tests.");
}
#else
#include <cmath>
#include <opencv2/core.hpp>

#include "algorithms/bag/bag_source.h"

using namespace rostest;
using homesight::ErrorCategory;

namespace {

homesight::Registry& registry() { return homesight::test::plugin_registry(); }

NodeHarness rgbd_folder() {
  return NodeHarness(registry(), "io.rgbd",
                     "{path: '" + joinmap() + "', layout: slambook, fx: 518.0, fy: 519.0, cx: 325.5, cy: 253.5}");
}

void check_same_frame(const Frame& a, const Frame& b) {
  REQUIRE(a.cloud);
  REQUIRE(b.cloud);
  CHECK(a.cloud->width == b.cloud->width);
  CHECK(a.cloud->height == b.cloud->height);
  CHECK(a.intrinsics.fx == b.intrinsics.fx);
  CHECK(a.intrinsics.fy == b.intrinsics.fy);
  CHECK(a.intrinsics.cx == b.intrinsics.cx);
  CHECK(a.intrinsics.cy == b.intrinsics.cy);
  CHECK(a.intrinsics.width == b.intrinsics.width);
  CHECK(a.intrinsics.height == b.intrinsics.height);
  REQUIRE(a.cloud->size() == b.cloud->size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.cloud->size(); ++i) {
    const auto &p = (*a.cloud)[i], &q = (*b.cloud)[i];
    const bool same_xyz = (std::isnan(p.z) && std::isnan(q.z)) ||
                          (std::abs(p.x - q.x) < 1e-6f && std::abs(p.y - q.y) < 1e-6f && std::abs(p.z - q.z) < 1e-6f);
    if (!same_xyz || p.r != q.r || p.g != q.g || p.b != q.b || p.a != q.a) ++differ;
  }
  CHECK(differ == 0);
  CHECK(a.has_pose == b.has_pose);
  CHECK((a.camera_pose.matrix() - b.camera_pose.matrix()).cwiseAbs().maxCoeff() < 1e-9);
}

}  // namespace

TEST_CASE("ros.bag gives io.rgbd's frames and poses on the same images") {
  if (joinmap().empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  homesight::test::TempDir tmp("homesight-rosbag");
  const std::string bag = tmp / "joinMap.bag";
  write_joinmap_bag(bag);

  NodeHarness folder = rgbd_folder();
  NodeHarness reader(registry(), "ros.bag", bag_params(bag));
  const auto fs = enumerate(folder);
  const auto bs = enumerate(reader);
  REQUIRE(bs.size() == 5);
  REQUIRE(fs.size() == 5);
  for (std::size_t k = 0; k < 5; ++k) {
    CAPTURE(k);
    CHECK(bs[k].id == homesight::rosio::stamp_id(stamp_of(int(k)).sec, stamp_of(int(k)).nsec));
    CHECK(bs[k].sequence == "joinMap");
    CHECK(bs[k].view == int(k));
    const Frame fb = read_one(reader, bs[k]);
    CHECK(fb.has_pose);
    CHECK(fb.timestamp == doctest::Approx(stamp_of(int(k)).toSec()));
    check_same_frame(fb, read_one(folder, fs[k]));
  }
  CHECK(bs[0].id == "1000.000000000");
  CHECK(bs[1].id == "1000.500000000");

  SUBCASE("depth in metres (32FC1) and depth 10 ms after colour give the same frames") {
    const std::string bag2 = tmp / "metres.bag";
    write_joinmap_bag(bag2, {0.01, "32FC1", true});
    NodeHarness r2(registry(), "ros.bag", bag_params(bag2));
    const auto s2 = enumerate(r2);
    REQUIRE(s2.size() == 5);
    const Frame a = read_one(r2, s2[3]);
    const Frame b = read_one(folder, fs[3]);
    // float metres vs millimetres / 1000: the same depths to float precision.
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.cloud->size(); ++i)
      if (std::isnan((*a.cloud)[i].z) != std::isnan((*b.cloud)[i].z) ||
          (!std::isnan((*a.cloud)[i].z) && std::abs((*a.cloud)[i].z - (*b.cloud)[i].z) > 1e-6f))
        ++differ;
    CHECK(differ == 0);
    // Beyond the tolerance each colour image has no depth partner: a data error per sample.
    NodeHarness tight(registry(), "ros.bag", bag_params(bag2, "sync_tolerance: 0.005"));
    const auto s3 = enumerate(tight);
    REQUIRE(s3.size() == 5);
    const Error e = error_of([&] { read_one(tight, s3[1]); });
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(contains(e.what(), kColor));
    CHECK(contains(e.what(), "1000.500000000"));
    CHECK(contains(e.what(), "no depth image"));
  }

  SUBCASE("frame_step, start and duration pick stamps") {
    NodeHarness step(registry(), "ros.bag", bag_params(bag, "frame_step: 2"));
    const auto s = enumerate(step);
    REQUIRE(s.size() == 3);
    CHECK(s[1].id == "1001.000000000");
    NodeHarness window(registry(), "ros.bag", bag_params(bag, "start: 0.6, duration: 1.0"));
    const auto w = enumerate(window);
    REQUIRE(w.size() == 2);
    CHECK(w[0].id == "1001.000000000");
    CHECK(w[1].id == "1001.500000000");
  }

  SUBCASE("without world_frame there are no poses") {
    NodeHarness r(registry(), "ros.bag",
                  std::string("{path: '") + bag + "', color_topic: " + kColor + ", depth_topic: " + kDepth +
                      ", info_topic: " + kInfo + "}");
    const auto s = enumerate(r);
    CHECK_FALSE(read_one(r, s[0]).has_pose);
  }
}

TEST_CASE("ros.bag: unknown topics are config errors listing the bag's topics; bad messages fail their sample") {
  if (joinmap().empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  homesight::test::TempDir tmp("homesight-rosbag-errors");
  const std::string bag = tmp / "bad.bag";
  write_joinmap_bag(bag, {0.0, "bad", true});

  {
    NodeHarness r(registry(), "ros.bag",
                  std::string("{path: '") + bag + "', color_topic: /camera/rgb/image_raw, depth_topic: " + kDepth +
                      ", info_topic: " + kInfo + "}");
    const Error e = error_of([&] { enumerate(r); });
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(e.param() == "color_topic");
    CHECK(contains(e.what(), "/camera/rgb/image_raw is not in bad.bag"));
    CHECK(contains(e.what(), std::string(kColor) + " (sensor_msgs/Image)"));
    CHECK(contains(e.what(), "/tf (tf2_msgs/TFMessage)"));
  }
  {
    NodeHarness r(registry(), "ros.bag",
                  std::string("{path: '") + bag + "', color_topic: " + kInfo + ", depth_topic: " + kDepth +
                      ", info_topic: " + kInfo + "}");
    const Error e = error_of([&] { enumerate(r); });
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(contains(e.what(), "is sensor_msgs/CameraInfo, not sensor_msgs/Image"));
  }
  {
    NodeHarness r(registry(), "ros.bag", bag_params(tmp / "missing.bag"));
    const Error e = error_of([&] { enumerate(r); });
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(e.param() == "path");
  }
  {
    // The third view's depth message has an encoding nobody can read: only that sample fails.
    NodeHarness r(registry(), "ros.bag", bag_params(bag));
    const auto s = enumerate(r);
    REQUIRE(s.size() == 5);
    CHECK(read_one(r, s[1]).cloud);
    const Error e = error_of([&] { read_one(r, s[2]); });
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.sample() == "1001.000000000");
    CHECK(contains(e.what(), std::string("topic ") + kDepth + " at stamp 1001.000000000"));
    CHECK(contains(e.what(), "yuv422"));
    CHECK(read_one(r, s[3]).cloud);
  }
  {
    // tf asked for a frame the bag's /tf does not have: each sample's data error names /tf.
    NodeHarness r(registry(), "ros.bag", bag_params(bag, "camera_frame: base_link"));
    const auto s = enumerate(r);
    const Error e = error_of([&] { read_one(r, s[0]); });
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(contains(e.what(), "topic /tf at stamp 1000.000000000"));
    CHECK(contains(e.what(), "base_link"));
  }
}

TEST_CASE("homesight bag lists topics, types, counts and rates") {
  if (joinmap().empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  homesight::test::TempDir tmp("homesight-bag-cli");
  const std::string bag = tmp / "joinMap.bag";
  write_joinmap_bag(bag);
  const auto r = homesight::test::run_cli({"bag", bag});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "duration: 2.000 s"));
  CHECK(contains(r.out, "messages: 20"));
  for (const char* t : {kColor, kDepth, kInfo, "/tf "}) {
    CAPTURE(t);
    CHECK(contains(r.out, t));
  }
  CHECK(contains(r.out, "sensor_msgs/CameraInfo"));
  CHECK(contains(r.out, "2.00"));  // 5 messages over 2 s
  const auto missing = homesight::test::run_cli({"bag", tmp / "nothing.bag"});
  CHECK(missing.exit_code == 2);
  CHECK(contains(missing.err, "nothing.bag does not exist"));
}
#endif

#ifdef HOMESIGHT_WITH_ROS
#include <nav_msgs/Odometry.h>
#include <pcl_conversions/pcl_conversions.h>

namespace {

// A 4x3 frame at t = 1.25 s between two poses (t = 1.0 s at the origin, t = 1.5 s 1 m along x,
// turned 90° about z) on /tf and on /odom, and the same points as an organized PointCloud2.
void write_small_bag(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  const ros::Time t(1, 250000000);
  cv::Mat color(3, 4, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(1500));
  bag.write(kColor, t, image_msg(color, "bgr8", t));
  bag.write(kDepth, t, image_msg(depth, "16UC1", t));
  sensor_msgs::CameraInfo info;
  info.header.stamp = t;
  info.width = 4, info.height = 3;
  info.K = {2.0, 0, 1.5, 0, 2.0, 1.0, 0, 0, 1};
  bag.write(kInfo, t, info);
  for (int i = 0; i < 2; ++i) {
    const ros::Time ti(1, i ? 500000000 : 0);
    const double s = std::sin(i * M_PI / 4), c = std::cos(i * M_PI / 4);  // half of 90° about z
    tf2_msgs::TFMessage tf;
    geometry_msgs::TransformStamped ts;
    ts.header.stamp = ti;
    ts.header.frame_id = "map";
    ts.child_frame_id = kCameraFrame;
    ts.transform.translation.x = i;
    ts.transform.rotation.z = s, ts.transform.rotation.w = c;
    tf.transforms.push_back(ts);
    bag.write("/tf", ti, tf);
    nav_msgs::Odometry odom;
    odom.header.stamp = ti;
    odom.header.frame_id = "odom";
    odom.pose.pose.position.x = i;
    odom.pose.pose.orientation.z = s, odom.pose.pose.orientation.w = c;
    bag.write("/odom", ti, odom);
  }
  pcl::PointCloud<pcl::PointXYZRGB> pc(4, 3);
  for (std::size_t i = 0; i < pc.size(); ++i) {
    pc[i].x = float(i), pc[i].y = 0.5f, pc[i].z = 2.0f;
    pc[i].r = 200, pc[i].g = 100, pc[i].b = std::uint8_t(i);
  }
  sensor_msgs::PointCloud2 msg;
  pcl::toROSMsg(pc, msg);
  msg.header.stamp = t;
  bag.write("/camera/points", t, msg);
  bag.close();
}

}  // namespace

TEST_CASE("ros.bag interpolates /tf and odometry at the image stamp; PointCloud2 topics") {
  homesight::test::TempDir tmp("homesight-rosbag-small");
  const std::string bag = tmp / "small.bag";
  write_small_bag(bag);
  const std::string images = std::string("path: '") + bag + "', color_topic: " + kColor + ", depth_topic: " + kDepth +
                             ", info_topic: " + kInfo;
  // Halfway in time: halfway along x, 45° about z.
  const Eigen::AngleAxisd half(M_PI / 4, Eigen::Vector3d::UnitZ());
  {
    NodeHarness r(registry(), "ros.bag", "{" + images + ", world_frame: map}");
    const auto s = enumerate(r);
    REQUIRE(s.size() == 1);
    CHECK(s[0].id == "1.250000000");
    const Frame f = read_one(r, s[0]);
    REQUIRE(f.has_pose);
    CHECK(f.camera_pose.translation().x() == doctest::Approx(0.5));
    CHECK((f.camera_pose.linear() - half.toRotationMatrix()).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(f.intrinsics.fx == 2.0);
    CHECK(f.intrinsics.cx == 1.5);
    const auto& p = (*f.cloud)[0];  // u = 0, v = 0, z = 1.5 m
    CHECK(p.z == doctest::Approx(1.5));
    CHECK(p.x == doctest::Approx((0 - 1.5) * 1.5 / 2.0));
    CHECK(p.r == 30);
    CHECK(p.b == 10);
  }
  {
    // The camera 0.3 m above the base, looking along the base's x axis.
    NodeHarness r(registry(), "ros.bag",
                  "{" + images + ", odom_topic: /odom, mounting: [0, 0, 0.3, -0.5, 0.5, -0.5, 0.5]}");
    const auto s = enumerate(r);
    const Frame f = read_one(r, s[0]);
    REQUIRE(f.has_pose);
    Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
    mount.translation() = Eigen::Vector3d(0, 0, 0.3);
    mount.linear() = Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5).toRotationMatrix();
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(0.5, 0, 0);
    base.linear() = half.toRotationMatrix();
    CHECK(((base * mount).matrix() - f.camera_pose.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    // The optical axis (camera z) points along the base's heading (45° in the world).
    const Eigen::Vector3d z = f.camera_pose.linear().col(2);
    CHECK(z.x() == doctest::Approx(std::cos(M_PI / 4)));
    CHECK(z.y() == doctest::Approx(std::sin(M_PI / 4)));
  }
  {
    NodeHarness r(registry(), "ros.bag",
                  std::string("{path: '") + bag + "', cloud_topic: /camera/points, info_topic: " + kInfo + "}");
    const auto s = enumerate(r);
    REQUIRE(s.size() == 1);
    const Frame f = read_one(r, s[0]);
    CHECK_FALSE(f.has_pose);
    REQUIRE(f.organized());
    CHECK(f.cloud->width == 4);
    CHECK(f.intrinsics.fx == 2.0);
    CHECK((*f.cloud)[5].x == 5.0f);
    CHECK((*f.cloud)[5].z == 2.0f);
    CHECK((*f.cloud)[5].r == 200);
    CHECK((*f.cloud)[5].b == 5);
  }
}

TEST_CASE("io.rosbag, the old name of ros.bag, still loads, and inspect says to use ros.bag") {
  homesight::test::TempDir tmp("homesight-rosbag-alias");
  NodeHarness old_name(registry(), "io.rosbag", bag_params(tmp / "missing.bag"));
  CHECK(old_name.contract().type() == "ros.bag");
  const Error e = error_of([&] { enumerate(old_name); });
  CHECK(e.param() == "path");  // the same node: ros.bag's parameters and checks

  const auto one = homesight::test::run_cli({"inspect", "io.rosbag"});
  CHECK(one.exit_code == 0);
  CHECK(contains(one.out, "ros.bag  [plugin ros]"));
  CHECK(contains(one.err, "warning: node type 'io.rosbag' is deprecated; use 'ros.bag'"));
  const auto all = homesight::test::run_cli({"inspect"});
  CHECK(all.exit_code == 0);
  CHECK(contains(all.out, "deprecated names:\n  io.rosbag -> ros.bag\n"));
  CHECK(!contains(all.out, "io.rosbag  [plugin"));
}
#endif
