#pragma once
// The scene interpretation picture of thesis figure 4-5, and the raw label PNG.
#include <opencv2/core.hpp>
#include <string>

#include "homesight/types/geometry.h"
#include "homesight/types/segment.h"

namespace homesight::eval {

// Red floor, blue walls, green objects (one shade per kept candidate, in `kept` order), black
// rejected candidates, white too far, grey unmeasured. BGR, labels.height x labels.width.
cv::Mat scene_picture(const LabelImage& labels, const Segments* kept);
// The codes themselves as an 8-bit single-channel image.
cv::Mat label_codes(const LabelImage& labels);
// Writes `image` as PNG at `path` atomically (temporary file + rename); throws Error(Data).
void write_png(const cv::Mat& image, const std::string& path);

}  // namespace homesight::eval
