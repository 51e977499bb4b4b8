#pragma once
// Helpers for the ROS tests: a bag written with the rosbag C++ API from the five posed slambook
// views (../shared/data/real/slambook/ch5/joinMap), and reading a source through NodeHarness.
#ifdef HOMESIGHT_WITH_ROS
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/formats/images.h"
#include "homesight/error.h"
#include "homesight/harness.h"
#include "homesight/types/frame.h"
#include "test_support.h"

namespace rostest {

using homesight::Error;
using homesight::Frame;
using homesight::NodeHarness;
using homesight::SampleInfo;

constexpr const char* kColor = "/camera/rgb/image_color";
constexpr const char* kDepth = "/camera/depth_registered/image_raw";
constexpr const char* kInfo = "/camera/rgb/camera_info";
constexpr const char* kCameraFrame = "camera_rgb_optical_frame";

inline std::string joinmap() {
  const std::string real = homesight::test::real_data_dir();
  return real.empty() ? real : real + "/slambook/ch5/joinMap";
}

// The stamp of view k (0-based): 0.5 s apart from t = 1000 s.
inline ros::Time stamp_of(int k) { return ros::Time(1000, 0) + ros::Duration(0.5 * k); }

inline sensor_msgs::Image image_msg(const cv::Mat& m, const std::string& encoding, ros::Time t) {
  sensor_msgs::Image img;
  img.header.stamp = t;
  img.header.frame_id = kCameraFrame;
  img.width = std::uint32_t(m.cols), img.height = std::uint32_t(m.rows);
  img.encoding = encoding;
  img.step = std::uint32_t(m.cols * m.elemSize());
  img.data.resize(std::size_t(img.step) * img.height);
  for (int v = 0; v < m.rows; ++v) std::memcpy(&img.data[std::size_t(v) * img.step], m.ptr(v), img.step);
  return img;
}

struct BagOptions {
  double depth_offset = 0.0;             // seconds between a colour image and its depth image
  std::string depth_encoding = "16UC1";  // "32FC1": metres; "bad" breaks view 3's depth message
  bool tf = true;
};

// Writes the joinMap views as a bag as a robot would record them: colour (bgr8), registered
// depth, CameraInfo with the sequence's intrinsics (MANIFEST.md) and the camera pose on /tf
// (pose.txt: camera-to-world, tx ty tz qx qy qz qw).
inline void write_joinmap_bag(const std::string& path, const BagOptions& o = {}) {
  const std::string dir = joinmap();
  std::ifstream poses(dir + "/pose.txt");
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int k = 0; k < 5; ++k) {
    double tx, ty, tz, qx, qy, qz, qw;
    poses >> tx >> ty >> tz >> qx >> qy >> qz >> qw;
    REQUIRE(bool(poses));
    const ros::Time t = stamp_of(k);
    const cv::Mat color = homesight::io::images::load_color(dir + "/color/" + std::to_string(k + 1) + ".png");
    cv::Mat depth = homesight::io::images::load_depth(dir + "/depth/" + std::to_string(k + 1) + ".pgm");
    std::string enc = "16UC1";
    if (o.depth_encoding == "32FC1") {
      depth.convertTo(depth, CV_32F, 1.0 / 1000.0);
      enc = "32FC1";
    } else if (o.depth_encoding == "bad" && k == 2) {
      enc = "yuv422";
    }
    sensor_msgs::CameraInfo info;
    info.header.stamp = t;
    info.header.frame_id = kCameraFrame;
    info.width = std::uint32_t(color.cols), info.height = std::uint32_t(color.rows);
    info.distortion_model = "plumb_bob";
    info.D.assign(5, 0.0);
    info.K = {518.0, 0, 325.5, 0, 519.0, 253.5, 0, 0, 1};
    info.P = {518.0, 0, 325.5, 0, 0, 519.0, 253.5, 0, 0, 0, 1, 0};
    info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    if (o.tf) {
      tf2_msgs::TFMessage tf;
      geometry_msgs::TransformStamped ts;
      ts.header.stamp = t;
      ts.header.frame_id = "world";
      ts.child_frame_id = kCameraFrame;
      ts.transform.translation.x = tx, ts.transform.translation.y = ty, ts.transform.translation.z = tz;
      ts.transform.rotation.x = qx, ts.transform.rotation.y = qy, ts.transform.rotation.z = qz,
      ts.transform.rotation.w = qw;
      tf.transforms.push_back(ts);
      bag.write("/tf", t, tf);
    }
    const ros::Time td = t + ros::Duration(o.depth_offset);
    bag.write(kColor, t, image_msg(color, "bgr8", t));
    bag.write(kDepth, td, image_msg(depth, enc, td));
    bag.write(kInfo, t, info);
  }
  bag.close();
}

// The ros.bag parameters for that bag, plus `extra` (YAML flow mapping entries).
inline std::string bag_params(const std::string& bag, const std::string& extra = "") {
  return "{path: '" + bag + "', color_topic: " + kColor + ", depth_topic: " + kDepth + ", info_topic: " + kInfo +
         ", world_frame: world" + (extra.empty() ? "" : ", " + extra) + "}";
}

// pipelines/real_livingroom.yaml with its io.rgbd source replaced by ros.bag on `bag`
// (everything after the source untouched), written to `yaml_path`.
inline void write_livingroom_bag_pipeline(const std::string& bag, const std::string& yaml_path) {
  std::string yaml = homesight::test::read_file(homesight::test::source_dir() + "/pipelines/real_livingroom.yaml");
  const std::string type_line = "    type: io.rgbd\n";
  const auto at = yaml.find(type_line);
  REQUIRE(at != std::string::npos);
  const auto params_end = yaml.find('\n', yaml.find("    params:", at));
  REQUIRE(params_end != std::string::npos);
  yaml.replace(at, params_end + 1 - at, "    type: ros.bag\n    params: " + bag_params(bag) + "\n");
  homesight::test::write_file(yaml_path, yaml);
}

inline std::vector<SampleInfo> enumerate(NodeHarness& h) {
  return dynamic_cast<homesight::SourceNode&>(h.node()).enumerate();
}

inline Frame read_one(NodeHarness& h, const SampleInfo& s) {
  h.sample(s);
  return h.process().get<Frame>("frame");
}

inline Error error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  FAIL("no homesight::Error thrown");
  return homesight::internal_error("unreachable");
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace rostest
#endif
