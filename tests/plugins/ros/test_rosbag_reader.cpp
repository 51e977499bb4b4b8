// io.rosbag on a bag written from the five posed slambook views: the same frames and poses as
// io.rgbd reading the folder, depth in mm and in metres, colour and depth out of step within the
// tolerance, frame_step / start / duration, and errors naming the topic and stamp.
#include "ros_test_util.h"
#include "test_support.h"

#ifndef HOMESIGHT_WITH_ROS
TEST_CASE("io.rosbag (skipped: built without ROS 1)") {
  MESSAGE("ROS 1 packages were not found at configure time; scripts/setup.sh installs them. Skipping the ROS tests.");
}
#else
#include <cmath>

#include "bag/bag_source.h"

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

TEST_CASE("io.rosbag gives io.rgbd's frames and poses on the same images") {
  if (joinmap().empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  homesight::test::TempDir tmp("homesight-rosbag");
  const std::string bag = tmp / "joinMap.bag";
  write_joinmap_bag(bag);

  NodeHarness folder = rgbd_folder();
  NodeHarness reader(registry(), "io.rosbag", bag_params(bag));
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
    NodeHarness r2(registry(), "io.rosbag", bag_params(bag2));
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
    NodeHarness tight(registry(), "io.rosbag", bag_params(bag2, "sync_tolerance: 0.005"));
    const auto s3 = enumerate(tight);
    REQUIRE(s3.size() == 5);
    const Error e = error_of([&] { read_one(tight, s3[1]); });
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(contains(e.what(), kColor));
    CHECK(contains(e.what(), "1000.500000000"));
    CHECK(contains(e.what(), "no depth image"));
  }

  SUBCASE("frame_step, start and duration pick stamps") {
    NodeHarness step(registry(), "io.rosbag", bag_params(bag, "frame_step: 2"));
    const auto s = enumerate(step);
    REQUIRE(s.size() == 3);
    CHECK(s[1].id == "1001.000000000");
    NodeHarness window(registry(), "io.rosbag", bag_params(bag, "start: 0.6, duration: 1.0"));
    const auto w = enumerate(window);
    REQUIRE(w.size() == 2);
    CHECK(w[0].id == "1001.000000000");
    CHECK(w[1].id == "1001.500000000");
  }

  SUBCASE("without world_frame there are no poses") {
    NodeHarness r(registry(), "io.rosbag",
                  std::string("{path: '") + bag + "', color_topic: " + kColor + ", depth_topic: " + kDepth + ", info_topic: " + kInfo + "}");
    const auto s = enumerate(r);
    CHECK_FALSE(read_one(r, s[0]).has_pose);
  }
}

TEST_CASE("io.rosbag: unknown topics are config errors listing the bag's topics; bad messages fail their sample") {
  if (joinmap().empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  homesight::test::TempDir tmp("homesight-rosbag-errors");
  const std::string bag = tmp / "bad.bag";
  write_joinmap_bag(bag, {0.0, "bad", true});

  {
    NodeHarness r(registry(), "io.rosbag",
                  std::string("{path: '") + bag + "', color_topic: /camera/rgb/image_raw, depth_topic: " + kDepth + ", info_topic: " + kInfo + "}");
    const Error e = error_of([&] { enumerate(r); });
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(e.param() == "color_topic");
    CHECK(contains(e.what(), "/camera/rgb/image_raw is not in bad.bag"));
    CHECK(contains(e.what(), std::string(kColor) + " (sensor_msgs/Image)"));
    CHECK(contains(e.what(), "/tf (tf2_msgs/TFMessage)"));
  }
  {
    NodeHarness r(registry(), "io.rosbag",
                  std::string("{path: '") + bag + "', color_topic: " + kInfo + ", depth_topic: " + kDepth + ", info_topic: " + kInfo + "}");
    const Error e = error_of([&] { enumerate(r); });
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(contains(e.what(), "is sensor_msgs/CameraInfo, not sensor_msgs/Image"));
  }
  {
    NodeHarness r(registry(), "io.rosbag", bag_params(tmp / "missing.bag"));
    const Error e = error_of([&] { enumerate(r); });
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(e.param() == "path");
  }
  {
    // The third view's depth message has an encoding nobody can read: only that sample fails.
    NodeHarness r(registry(), "io.rosbag", bag_params(bag));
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
    NodeHarness r(registry(), "io.rosbag", bag_params(bag, "camera_frame: base_link"));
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
