// eval.scene_picture — thesis figure 4-5 as PNG files.
#include "segmentation_picture.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "homesight/atomic_file.h"
#include "homesight/node.h"
#include "homesight/params.h"
#include "segmentation_metrics.h"

namespace homesight::eval {

namespace {
cv::Vec3b green_shade(std::size_t k) {
  // Distinct greens: the green channel stays high, red and blue vary a little.
  static const cv::Vec3b shades[] = {{40, 200, 40},  {90, 255, 60}, {30, 150, 20},  {120, 230, 0},
                                     {0, 180, 100},  {60, 120, 30}, {150, 255, 150}, {0, 220, 160}};
  return shades[k % (sizeof shades / sizeof shades[0])];
}
}  // namespace

cv::Mat scene_picture(const LabelImage& labels, const Segments* kept) {
  cv::Mat img(labels.height, labels.width, CV_8UC3, cv::Scalar(128, 128, 128));
  const std::size_t n = std::size_t(labels.width) * std::size_t(labels.height);
  for (std::size_t i = 0; i < n && i < labels.labels.size(); ++i) {
    cv::Vec3b& px = img.at<cv::Vec3b>(int(i / std::size_t(labels.width)), int(i % std::size_t(labels.width)));
    switch (labels.labels[i]) {
      case kSegFloor: px = {0, 0, 255}; break;
      case kSegWall: px = {255, 0, 0}; break;
      case kSegObject: px = green_shade(0); break;
      case kSegRejected: px = {0, 0, 0}; break;
      case kSegTooFar: px = {255, 255, 255}; break;
      default: break;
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

namespace {

class ScenePicture : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("Writes one PNG per sample, <dir>/<sample id>.png: the scene interpretation picture of thesis figure 4-5 "
          "(style 'interpretation': red floor, blue walls, green objects in one shade per kept candidate, black "
          "rejected candidates, white too far, grey unmeasured) or the label codes themselves (style 'codes': an "
          "8-bit image of 0 invalid, 1 floor, 2 wall, 3 object, 4 rejected, 5 too far).");
    c.input<LabelImage>("labels", "a segmentation's label image");
    c.input<Segments>("segments", "the kept candidates, for one shade each (optional)").optional();
    c.param_enum("style", "interpretation", {"interpretation", "codes"}, "what the PNG shows");
    c.param_string("dir", "",
                   "where the PNGs go: empty = this node's artifact directory; a relative path is taken inside the run "
                   "directory (dir: labels → <run>/labels/<sample>.png); an absolute one as it is");
  }
  void configure(const Params& p) override {
    style_ = p.string("style");
    dir_ = p.string("dir");
  }
  void process(ProcessContext& ctx) override {
    const LabelImage& labels = ctx.in<LabelImage>("labels");
    if (labels.width <= 0 || labels.height <= 0 || labels.labels.size() != std::size_t(labels.width) * std::size_t(labels.height)) {
      if (labels.labels.empty()) return;  // an empty frame: nothing to draw
      throw data_error("label image of " + std::to_string(labels.labels.size()) + " pixels is not " +
                       std::to_string(labels.width) + "x" + std::to_string(labels.height))
          .node(ctx.node())
          .port("labels")
          .sample(ctx.sample().id);
    }
    const Segments* kept = ctx.has("segments") ? &ctx.in<Segments>("segments") : nullptr;
    const cv::Mat img = style_ == "codes" ? label_codes(labels) : scene_picture(labels, kept);
    const std::string dir = output_dir(ctx);
    try {
      write_png(img, dir + "/" + ctx.sample().id + ".png");
    } catch (Error& e) {
      throw e.node(ctx.node()).sample(ctx.sample().id);
    }
  }

 private:
  std::string output_dir(const ProcessContext& ctx) const {
    namespace fs = std::filesystem;
    if (dir_.empty()) return ctx.artifact_dir();
    const fs::path d(dir_);
    if (d.is_absolute()) return dir_;
    // The run directory is the parent of artifacts/<node>; outside a run (a test harness) the
    // artifact directory itself is the base.
    const fs::path art(ctx.artifact_dir());
    const fs::path base = art.parent_path().filename() == "artifacts" ? art.parent_path().parent_path() : art;
    return (base / d).string();
  }

  std::string style_, dir_;
};

}  // namespace

void register_scene_picture(Registry& r) { r.node<ScenePicture>("eval.scene_picture"); }

}  // namespace homesight::eval
