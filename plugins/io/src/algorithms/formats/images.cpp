#include "algorithms/formats/images.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <limits>

#include "algorithms/formats/files.h"
#include "homesight/error.h"

namespace homesight::io::images {

namespace {
std::string size_str(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

cv::Mat read(const std::string& path, int flags, const char* what) {
  if (const std::string why = files::not_a_regular_file(path); !why.empty()) {
    if (why == "missing") throw data_error(std::string("missing ") + what + " image " + path);
    throw data_error(std::string("cannot read ") + what + " image " + path + ": it " + why);
  }
  cv::Mat m;
  try {
    m = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    throw data_error(std::string("unreadable ") + what + " image " + path + ": " + e.what());
  }
  if (m.empty()) throw data_error(std::string("unreadable ") + what + " image " + path + " (not a valid image file)");
  return m;
}
}  // namespace

cv::Mat load_color(const std::string& path) { return read(path, cv::IMREAD_COLOR, "colour"); }

cv::Mat load_depth(const std::string& path) {
  cv::Mat m = read(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR, "depth");
  if (m.channels() != 1 || (m.depth() != CV_16U && m.depth() != CV_32F))
    throw data_error("depth image " + path + " must be single-channel 16-bit (or 32-bit float); it has " +
                     std::to_string(m.channels()) + " channel(s) of " + (m.depth() == CV_8U ? "8" : "other") +
                     "-bit data");
  return m;
}

cv::Mat load_mask(const std::string& path) { return read(path, cv::IMREAD_GRAYSCALE, "mask"); }

void require_same_size(const cv::Mat& color, const std::string& color_path, const cv::Mat& depth,
                       const std::string& depth_path) {
  if (color.size() != depth.size())
    throw data_error("colour image " + color_path + " is " + size_str(color) + " but depth image " + depth_path +
                     " is " + size_str(depth) + ": only registered depth (same size as the colour image) is supported");
}

Frame::Cloud::Ptr back_project(const cv::Mat& color, const cv::Mat& depth, const Intrinsics& k,
                               const DepthConversion& conv) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto cloud = pcl::make_shared<Frame::Cloud>();
  cloud->width = std::uint32_t(depth.cols);
  cloud->height = std::uint32_t(depth.rows);
  cloud->is_dense = false;
  cloud->resize(std::size_t(depth.cols) * std::size_t(depth.rows));
  const double max_depth = conv.max_depth > 0 ? conv.max_depth : std::numeric_limits<double>::infinity();
  const bool is16 = depth.depth() == CV_16U;
  for (int v = 0; v < depth.rows; ++v) {
    const cv::Vec3b* crow = color.ptr<cv::Vec3b>(v);
    for (int u = 0; u < depth.cols; ++u) {
      auto& p = (*cloud)[std::size_t(v) * depth.cols + u];
      p.b = crow[u][0], p.g = crow[u][1], p.r = crow[u][2], p.a = 255;
      double z;
      if (is16) {
        const std::uint16_t d = depth.at<std::uint16_t>(v, u);
        z = (d == 0 || (conv.invalid && d == conv.invalid)) ? 0.0 : d / conv.scale;
      } else {
        const float d = depth.at<float>(v, u);
        z = std::isfinite(d) && d > 0 ? d / conv.scale : 0.0;
      }
      if (z <= 0 || z < conv.min_depth || z > max_depth) {
        p.x = p.y = p.z = nan;
        continue;
      }
      p.x = float((u - k.cx) * z / k.fx);
      p.y = float((v - k.cy) * z / k.fy);
      p.z = float(z);
    }
  }
  return cloud;
}

cv::Mat color_of(const Frame::Cloud& cloud) {
  cv::Mat img(int(cloud.height), int(cloud.width), CV_8UC3);
  for (int v = 0; v < img.rows; ++v) {
    cv::Vec3b* row = img.ptr<cv::Vec3b>(v);
    for (int u = 0; u < img.cols; ++u) {
      const auto& p = cloud[std::size_t(v) * cloud.width + u];
      row[u] = cv::Vec3b(p.b, p.g, p.r);
    }
  }
  return img;
}

void save_png(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, bytes);
  } catch (const cv::Exception& e) {
    throw data_error("cannot encode " + path + " as PNG: " + e.what());
  }
  if (!ok) throw data_error("cannot encode " + path + " as PNG");
  files::write_atomic(path, bytes);
}

}  // namespace homesight::io::images
