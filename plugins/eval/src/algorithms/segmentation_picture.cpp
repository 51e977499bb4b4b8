// The pictures of eval.scene_picture: thesis figure 4-5 and the label codes, as PNG files.
#include "segmentation_picture.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "homesight/atomic_file.h"
#include "homesight/error.h"
#include "segmentation_metrics.h"

namespace homesight::eval {

namespace {
cv::Vec3b green_shade(std::size_t k) {
  // Distinct greens: the green channel stays high, red and blue vary a little.
  static const cv::Vec3b shades[] = {{40, 200, 40}, {90, 255, 60}, {30, 150, 20},   {120, 230, 0},
                                     {0, 180, 100}, {60, 120, 30}, {150, 255, 150}, {0, 220, 160}};
  return shades[k % (sizeof shades / sizeof shades[0])];
}
}  // namespace

cv::Mat scene_picture(const LabelImage& labels, const Segments* kept) {
  cv::Mat img(labels.height, labels.width, CV_8UC3, cv::Scalar(128, 128, 128));
  const std::size_t n = std::size_t(labels.width) * std::size_t(labels.height);
  for (std::size_t i = 0; i < n && i < labels.labels.size(); ++i) {
    cv::Vec3b& px = img.at<cv::Vec3b>(int(i / std::size_t(labels.width)), int(i % std::size_t(labels.width)));
    switch (labels.labels[i]) {
      case kSegFloor:
        px = {0, 0, 255};
        break;
      case kSegWall:
        px = {255, 0, 0};
        break;
      case kSegObject:
        px = green_shade(0);
        break;
      case kSegRejected:
        px = {0, 0, 0};
        break;
      case kSegTooFar:
        px = {255, 255, 255};
        break;
      default:
        break;
    }
  }
  if (kept)
    for (std::size_t k = 0; k < kept->size(); ++k)
      for (int i : (*kept)[k].indices)
        if (i >= 0 && std::size_t(i) < n && labels.labels[std::size_t(i)] == kSegObject)
          img.at<cv::Vec3b>(i / labels.width, i % labels.width) = green_shade(k);
  return img;
}

cv::Mat label_codes(const LabelImage& labels) {
  cv::Mat img(labels.height, labels.width, CV_8UC1, cv::Scalar(0));
  for (std::size_t i = 0; i < labels.labels.size() && i < img.total(); ++i) img.data[i] = labels.labels[i];
  return img;
}

// Encoded in memory, written by the atomic writer (which names the OS's reason for a failure).
void write_png(const cv::Mat& image, const std::string& path) {
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = !image.empty() && cv::imencode(".png", image, bytes);
  } catch (const cv::Exception& e) {
    throw data_error("cannot write " + path + ": " + e.what());
  }
  if (!ok) throw data_error("cannot write " + path + (image.empty() ? " (empty image)" : ": the PNG encoder failed"));
  write_file_atomic(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace homesight::eval
