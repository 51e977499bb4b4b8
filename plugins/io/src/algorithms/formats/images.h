#pragma once
// Colour and depth images (OpenCV imgcodecs) and their back-projection into the Frame's
// organized cloud.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "homesight/types/frame.h"

namespace homesight::io::images {

// 8-bit BGR. Throws a data Error naming the file when it is missing or cannot be decoded.
cv::Mat load_color(const std::string& path);
// Single-channel 16-bit (or 32-bit float) depth. Throws a data Error naming the file when it is
// missing, cannot be decoded, or is not a single-channel 16-bit / float image.
cv::Mat load_depth(const std::string& path);
// 8-bit single channel (masks).
cv::Mat load_mask(const std::string& path);

// Throws a data Error when the two images differ in size (only registered depth is supported).
void require_same_size(const cv::Mat& color, const std::string& color_path, const cv::Mat& depth,
                       const std::string& depth_path);

struct DepthConversion {
  double scale = 1000.0;                    // depth image units per metre
  double min_depth = 0.0, max_depth = 0.0;  // metres; max 0 = no limit
  std::uint16_t invalid = 0;                // a 16-bit value that also means "no depth" besides 0 (0 = none)
};

// The organized cloud of a registered colour + depth pair (pinhole model: x = (u - cx) z / fx,
// y = (v - cy) z / fy). Pixels without valid depth get NaN coordinates but keep their colour.
Frame::Cloud::Ptr back_project(const cv::Mat& color_bgr, const cv::Mat& depth, const Intrinsics& k,
                               const DepthConversion& conv);

// The colour image of an organized cloud (8-bit BGR).
cv::Mat color_of(const Frame::Cloud& cloud);

// Encodes `image` as PNG and writes it atomically.
void save_png(const std::string& path, const cv::Mat& image);

}  // namespace homesight::io::images
