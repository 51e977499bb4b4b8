#include "algorithms/bag/convert.h"

#include <pcl_conversions/pcl_conversions.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "algorithms/formats/images.h"
#include "homesight/error.h"

namespace homesight::rosio {
namespace {

// The image's bytes as a cv::Mat header (no copy); checks the declared step and size against
// the data actually carried, since a truncated message would otherwise be read past its end.
cv::Mat wrap(const sensor_msgs::Image& m, int cv_type, const char* what) {
  const std::size_t elem = CV_ELEM_SIZE(cv_type);
  if (m.width == 0 || m.height == 0)
    throw data_error(std::string(what) + " image is empty (" + std::to_string(m.width) + "x" +
                     std::to_string(m.height) + ")");
  if (m.step < m.width * elem)
    throw data_error(std::string(what) + " image step " + std::to_string(m.step) +
                     " is less than width x pixel size (" + std::to_string(m.width * elem) + ")");
  if (m.data.size() < std::size_t(m.step) * m.height)
    throw data_error(std::string(what) + " image carries " + std::to_string(m.data.size()) + " bytes but " +
                     std::to_string(m.width) + "x" + std::to_string(m.height) + " with step " + std::to_string(m.step) +
                     " needs " + std::to_string(std::size_t(m.step) * m.height));
  if (m.is_bigendian && elem > 1 && cv_type != CV_8UC3 && cv_type != CV_8UC4)
    throw data_error(std::string(what) + " image is big-endian (" + m.encoding + "), which is not supported");
  return cv::Mat(int(m.height), int(m.width), cv_type, const_cast<std::uint8_t*>(m.data.data()), m.step);
}

cv::Mat color_bgr(const sensor_msgs::Image& m) {
  const std::string& e = m.encoding;
  cv::Mat out;
  if (e == "bgr8") {
    wrap(m, CV_8UC3, "colour").copyTo(out);
  } else if (e == "rgb8") {
    cv::cvtColor(wrap(m, CV_8UC3, "colour"), out, cv::COLOR_RGB2BGR);
  } else if (e == "bgra8") {
    cv::cvtColor(wrap(m, CV_8UC4, "colour"), out, cv::COLOR_BGRA2BGR);
  } else if (e == "rgba8") {
    cv::cvtColor(wrap(m, CV_8UC4, "colour"), out, cv::COLOR_RGBA2BGR);
  } else if (e == "mono8" || e == "8UC1") {
    cv::cvtColor(wrap(m, CV_8UC1, "colour"), out, cv::COLOR_GRAY2BGR);
  } else {
    throw data_error("colour image encoding '" + e + "' is not supported (rgb8, bgr8, rgba8, bgra8, mono8)");
  }
  return out;
}

}  // namespace

std::string stamp_id(std::uint32_t sec, std::uint32_t nsec) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%u.%09u", sec, nsec);
  return buf;
}

std::string message_place(const std::string& origin, const std::string& topic, std::uint32_t sec, std::uint32_t nsec) {
  return origin + ": topic " + topic + " at stamp " + stamp_id(sec, nsec);
}

Intrinsics intrinsics_from(const sensor_msgs::CameraInfo& info) {
  Intrinsics k;
  k.fx = info.K[0], k.cx = info.K[2], k.fy = info.K[4], k.cy = info.K[5];
  if (!(k.fx > 0) || !(k.fy > 0))
    throw data_error("CameraInfo has no focal length (K[0] = " + std::to_string(info.K[0]) +
                     ", K[4] = " + std::to_string(info.K[4]) + ")");
  k.width = int(info.width), k.height = int(info.height);
  return k;
}

Frame frame_from_images(const sensor_msgs::Image& color, const sensor_msgs::Image& depth,
                        const sensor_msgs::CameraInfo& info, const DepthSettings& ds) {
  Intrinsics k = intrinsics_from(info);
  const cv::Mat bgr = color_bgr(color);
  cv::Mat d;
  double scale = ds.depth_scale;
  if (depth.encoding == "16UC1" || depth.encoding == "mono16") {
    d = wrap(depth, CV_16UC1, "depth");
    if (scale <= 0) scale = 1000.0;
  } else if (depth.encoding == "32FC1") {
    d = wrap(depth, CV_32FC1, "depth");
    if (scale <= 0) scale = 1.0;
  } else {
    throw data_error("depth image encoding '" + depth.encoding +
                     "' is not supported (16UC1 or mono16 in mm, 32FC1 in m)");
  }
  if (bgr.cols != d.cols || bgr.rows != d.rows)
    throw data_error("colour is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + " but depth is " +
                     std::to_string(d.cols) + "x" + std::to_string(d.rows) + " (only registered depth is supported)");
  if ((k.width && k.width != d.cols) || (k.height && k.height != d.rows))
    throw data_error("CameraInfo is " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                     " but the images are " + std::to_string(d.cols) + "x" + std::to_string(d.rows));
  k.width = d.cols, k.height = d.rows;
  io::images::DepthConversion conv;
  conv.scale = scale;
  conv.min_depth = ds.min_depth;
  conv.max_depth = ds.max_depth;
  Frame f;
  f.intrinsics = k;
  f.cloud = io::images::back_project(bgr, d, k, conv);
  f.timestamp = color.header.stamp.toSec();
  return f;
}

Frame frame_from_cloud(const sensor_msgs::PointCloud2& msg, const Intrinsics& k) {
  bool x = false, y = false, z = false;
  for (const auto& field : msg.fields) {
    const bool f32 = field.datatype == sensor_msgs::PointField::FLOAT32;
    if (field.name == "x") x = f32;
    if (field.name == "y") y = f32;
    if (field.name == "z") z = f32;
  }
  if (!x || !y || !z) throw data_error("PointCloud2 needs float32 fields x, y and z");
  if (msg.data.size() < std::size_t(msg.row_step) * msg.height ||
      msg.row_step < std::size_t(msg.point_step) * msg.width)
    throw data_error("PointCloud2 carries " + std::to_string(msg.data.size()) + " bytes but " +
                     std::to_string(msg.width) + "x" + std::to_string(msg.height) + " points of " +
                     std::to_string(msg.point_step) + " bytes need " +
                     std::to_string(std::size_t(msg.point_step) * msg.width * msg.height));
  pcl::PCLPointCloud2 pc2;
  pcl_conversions::toPCL(msg, pc2);
  auto cloud = pcl::make_shared<Frame::Cloud>();
  // Fields the message lacks (colour) keep the point's defaults: black, alpha 255.
  pcl::MsgFieldMap map;
  pcl::createMapping<pcl::PointXYZRGBA>(pc2.fields, map);
  pcl::fromPCLPointCloud2(pc2, *cloud, map);
  Frame f;
  f.intrinsics = k;
  f.intrinsics.width = int(msg.width);
  f.intrinsics.height = int(msg.height);
  f.cloud = cloud;
  f.timestamp = msg.header.stamp.toSec();
  return f;
}

}  // namespace homesight::rosio
