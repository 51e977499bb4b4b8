// The RGB-D readers (plugins/io/src/algorithms/formats/images.cpp, poses.cpp, rgbd_layouts.cpp). The first
// byte chooses what the rest is:
//   0  a colour image (PNG/JPEG/...) → load_color, back-projected against a flat depth image
//   1  a depth image → load_depth, back-projected against a grey colour image
//   2  a slambook / TUM pose file (tx ty tz qx qy qz qw lines) → read_tq_lines
//   3  a 4x4 pose matrix file (7-Scenes) → from_matrix_file
//   4  a TUM sequence: rgb.txt, depth.txt, groundtruth.txt separated by "\n@@\n" → list_tum
//   5  a slambook sequence: pose.txt (colour frames 0..3 exist) → list_slambook
// Every failure must be a homesight::Error (data or config); poses that parse must be rigid.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "algorithms/formats/images.h"
#include "algorithms/formats/poses.h"
#include "algorithms/formats/rgbd_layouts.h"
#include "fuzz_util.h"
#include "homesight/error.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxPixels = std::size_t(4096) * 4096;

void check_pose(const io::poses::Parsed& p) {
  if (!p.ok()) return;  // an error message names file and line
  const Eigen::Matrix3d r = p.pose.linear();
  if (!r.allFinite() || !p.pose.translation().allFinite()) fuzz::fail("a parsed pose is not finite");
  if (!(r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6)) fuzz::fail("a parsed pose is not a rotation");
}

Intrinsics kinect() {
  Intrinsics k;
  k.fx = k.fy = 525.0;
  k.cx = 319.5;
  k.cy = 239.5;
  return k;
}

void image(int mode, const std::string& bytes) {
  const std::string path = fuzz::write_scratch(mode == 0 ? "img/color.png" : "img/depth.png", bytes);
  cv::Mat m = mode == 0 ? io::images::load_color(path) : io::images::load_depth(path);
  if (m.empty()) fuzz::fail("an image loaded empty");
  if (std::size_t(m.rows) * std::size_t(m.cols) > kMaxPixels) return;  // decodes fine; too big to back-project per run
  cv::Mat color = mode == 0 ? m : cv::Mat(m.size(), CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat depth = mode == 1 ? m : cv::Mat(m.size(), CV_16UC1, cv::Scalar(1000));
  if (mode == 0 && (m.type() != CV_8UC3)) fuzz::fail("load_color did not give 8-bit BGR");
  io::images::require_same_size(color, "c", depth, "d");
  io::images::DepthConversion conv;
  const auto cloud = io::images::back_project(color, depth, kinect(), conv);
  if (cloud->size() != std::size_t(m.rows) * std::size_t(m.cols)) fuzz::fail("back-projection lost pixels");
}

void sequence(int mode, const std::string& bytes) {
  const fs::path dir = fuzz::scratch() / (mode == 4 ? "tum" : "slambook");
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (mode == 4) {
    const auto parts = fuzz::split(bytes, "\n@@\n", 3);
    fuzz::write_scratch("tum/rgb.txt", parts[0]);
    fuzz::write_scratch("tum/depth.txt", parts[1]);
    if (!parts[2].empty()) fuzz::write_scratch("tum/groundtruth.txt", parts[2]);
    for (const auto& e : io::rgbd::list_tum(dir.string(), 0.02)) {
      if (e.color.empty() || e.depth.empty()) fuzz::fail("TUM entry without its images");
      if (e.has_pose) check_pose(e.pose);
    }
  } else {
    for (int k = 0; k < 4; ++k) fuzz::write_scratch("slambook/color/" + std::to_string(k) + ".png", "");
    fs::create_directories(dir / "depth");
    fuzz::write_scratch("slambook/pose.txt", bytes);
    const auto entries = io::rgbd::list_slambook(dir.string());
    if (entries.size() != 4) fuzz::fail("slambook listing lost frames");
    for (const auto& e : entries) check_pose(e.pose);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int mode = data[0] % 6;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (mode) {
      case 0:
      case 1:
        image(mode, bytes);
        break;
      case 2:
        for (const auto& p : io::poses::read_tq_lines(fuzz::write_scratch("pose.txt", bytes))) check_pose(p);
        break;
      case 3:
        check_pose(io::poses::from_matrix_file(fuzz::write_scratch("frame-000000.pose.txt", bytes)));
        break;
      default:
        sequence(mode, bytes);
        break;
    }
  } catch (const Error& e) {
    if (e.message().empty()) fuzz::fail("an Error without a message");
  } catch (const std::exception& e) {
    fuzz::fail(std::string("foreign exception: ") + e.what());
  }
  return 0;
}
