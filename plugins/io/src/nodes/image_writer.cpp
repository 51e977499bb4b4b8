// io.image_writer: a Frame's colour image and, when it has them, its ground-truth label images
// (and optionally its depth) as PNG files.
#include <opencv2/core.hpp>

#include <atomic>
#include <cmath>

#include "algorithms/formats/files.h"
#include "algorithms/formats/images.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/writer_support.h"

namespace homesight::io {
namespace {

class ImageWriter : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Writes each organized Frame as PNG images in dir: <id>_color.png (8-bit RGB), and when the frame has them "
        "<id>_instance.png (16-bit instance ids: 0 background, k = object id + 1) and <id>_class.png (8-bit class "
        "codes: "
        "0 none, 1 floor, 2 wall, 3 object); optionally <id>_depth.png (16-bit, depth x depth_scale, 0 = no depth). "
        "Unorganized clouds have no image: their colour/depth is skipped and counted in the report. "
        "Files are written atomically.");
    c.input<Frame>("frame", "the frame to write (organized for colour and depth)");
    c.param_string("dir", "", "output directory (created); empty = this node's directory in the run's artifacts");
    c.param_bool("color", true, "write the colour image");
    c.param_bool("instance_labels", true, "write the instance label image when the frame has one");
    c.param_bool("class_labels", true, "write the class label image when the frame has one");
    c.param_bool("depth", false, "write a 16-bit depth image");
    c.param_float("depth_scale", 1000.0, "depth image units per metre (1000 = millimetres)").unit("1/m").min(1e-9);
  }

  void configure(const Params& p) override {
    out_.configure(p.string("dir"));
    color_ = p.flag("color");
    instance_ = p.flag("instance_labels");
    class_ = p.flag("class_labels");
    depth_ = p.flag("depth");
    depth_scale_ = p.number("depth_scale");
  }

  void process(ProcessContext& ctx) override {
    const std::string& id = ctx.sample().id;
    try {
      const Frame& f = ctx.in<Frame>("frame");
      const std::string name = files::safe_name(id);
      // Image size: the organized cloud's, else (labels without a cloud) the intrinsics'.
      const int w = f.cloud ? int(f.cloud->width) : f.intrinsics.width;
      const int h = f.cloud ? int(f.cloud->height) : f.intrinsics.height;
      const std::size_t n = std::size_t(w) * std::size_t(h);
      if ((color_ || depth_) && f.cloud && !f.organized()) {
        ++unorganized_;  // no image to write: not the sample's fault, so reported, not an error
      } else if ((color_ || depth_) && f.cloud) {
        if (color_) write(ctx, name + "_color.png", images::color_of(*f.cloud));
        if (depth_) write(ctx, name + "_depth.png", depth_image(*f.cloud));
      }
      if (instance_ && !f.instance_labels.empty()) {
        check_size("instance", f.instance_labels.size(), n, w, h);
        cv::Mat m(h, w, CV_16UC1, const_cast<std::uint16_t*>(f.instance_labels.data()));
        write(ctx, name + "_instance.png", m);
      }
      if (class_ && !f.class_labels.empty()) {
        check_size("class", f.class_labels.size(), n, w, h);
        cv::Mat m(h, w, CV_8UC1, const_cast<std::uint8_t*>(f.class_labels.data()));
        write(ctx, name + "_class.png", m);
      }
    } catch (Error& e) {
      throw e.sample(id).node(ctx.node());
    }
  }

  void reset() override {
    out_.reset();
    unorganized_ = 0;
  }
  Json report() override {
    Json j = out_.report();
    j["unorganized_skipped"] = unorganized_.load();
    return j;
  }

 private:
  void write(ProcessContext& ctx, const std::string& file, const cv::Mat& image) {
    images::save_png(out_.path(ctx, file), image);
    out_.count();
  }

  static void check_size(const char* what, std::size_t have, std::size_t want, int w, int h) {
    if (have != want)
      throw data_error(std::string("the frame's ") + what + " label image has " + std::to_string(have) +
                       " pixels, not " + std::to_string(w) + "x" + std::to_string(h) + " = " + std::to_string(want));
  }

  cv::Mat depth_image(const Frame::Cloud& cloud) const {
    cv::Mat d(int(cloud.height), int(cloud.width), CV_16UC1, cv::Scalar(0));
    for (int v = 0; v < d.rows; ++v)
      for (int u = 0; u < d.cols; ++u) {
        const float z = cloud[std::size_t(v) * cloud.width + u].z;
        if (!std::isfinite(z) || z <= 0) continue;
        d.at<std::uint16_t>(v, u) = std::uint16_t(std::min(65535.0, std::round(z * depth_scale_)));
      }
    return d;
  }

  OutputDir out_;
  std::atomic<std::size_t> unorganized_{0};  // frames without an image grid (colour/depth skipped)
  bool color_ = true, instance_ = true, class_ = true, depth_ = false;
  double depth_scale_ = 1000.0;
};

}  // namespace

void register_image_writer(Registry& r) { r.node<ImageWriter>("io.image_writer"); }

}  // namespace homesight::io
