// io.snapshot: one PNG crop per segment (its bounding box), the rest of the crop greyed out or
// transparent, for looking at what a segmentation found.
#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "algorithms/formats/files.h"
#include "algorithms/formats/images.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "homesight/types/segment.h"
#include "nodes/writer_support.h"

namespace homesight::io {
namespace {

class SnapshotWriter : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Writes one PNG per segment, <dir>/<sample id>_seg<k>.png: the colour image cropped to the segment's pixel "
        "bounding box (plus margin); pixels outside the segment greyed (faded grey), transparent, or kept. Needs an "
        "organized frame. Empty segments are skipped. Files are written atomically.");
    c.input<Frame>("frame", "the organized frame the segments index into");
    c.input<Segments>("segments", "the segments to snapshot");
    c.param_string("dir", "", "output directory (created); empty = this node's directory in the run's artifacts");
    c.param_enum("background", "grey", {"grey", "transparent", "keep"},
                 "pixels outside the segment: faded grey, fully transparent (RGBA PNG), or unchanged");
    c.param_int("margin", 4, "pixels added around the bounding box on each side (clipped to the image)")
        .unit("px")
        .min(0);
  }

  void configure(const Params& p) override {
    out_.configure(p.string("dir"));
    background_ = p.string("background");
    margin_ = int(p.integer("margin"));
  }

  void process(ProcessContext& ctx) override {
    const std::string& id = ctx.sample().id;
    try {
      const Frame& f = ctx.in<Frame>("frame");
      if (!f.cloud || !f.organized())
        throw data_error("io.snapshot needs an organized frame (segments are cut out of its image)");
      const Segments& segs = ctx.in<Segments>("segments");
      const int w = int(f.cloud->width), h = int(f.cloud->height);
      const cv::Mat color = images::color_of(*f.cloud);
      const std::string name = files::safe_name(id);
      for (std::size_t k = 0; k < segs.size(); ++k) {
        const auto& idx = segs[k].indices;
        if (idx.empty()) continue;
        cv::Mat inside(h, w, CV_8UC1, cv::Scalar(0));
        int u0 = w, v0 = h, u1 = -1, v1 = -1;
        for (int i : idx) {
          if (i < 0 || i >= w * h)
            throw data_error("segment " + std::to_string(k) + " has point index " + std::to_string(i) +
                             " outside the " + std::to_string(w) + "x" + std::to_string(h) + " image");
          const int u = i % w, v = i / w;
          inside.at<std::uint8_t>(v, u) = 255;
          u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
        }
        const cv::Rect box(cv::Point(std::max(0, u0 - margin_), std::max(0, v0 - margin_)),
                           cv::Point(std::min(w, u1 + margin_ + 1), std::min(h, v1 + margin_ + 1)));
        images::save_png(out_.path(ctx, name + "_seg" + std::to_string(k) + ".png"), render(color(box), inside(box)));
        out_.count();
      }
    } catch (Error& e) {
      throw e.sample(id).node(ctx.node());
    }
  }

  void reset() override { out_.reset(); }
  Json report() override { return out_.report(); }

 private:
  cv::Mat render(const cv::Mat& crop, const cv::Mat& inside) const {
    if (background_ == "keep") return crop.clone();
    if (background_ == "transparent") {
      cv::Mat rgba;
      cv::cvtColor(crop, rgba, cv::COLOR_BGR2BGRA);
      for (int v = 0; v < rgba.rows; ++v)
        for (int u = 0; u < rgba.cols; ++u)
          if (!inside.at<std::uint8_t>(v, u)) rgba.at<cv::Vec4b>(v, u)[3] = 0;
      return rgba;
    }
    // grey: outside pixels desaturated and faded halfway to mid-grey, so the object stands out
    // while its surroundings stay recognisable.
    cv::Mat gray, faded, out = crop.clone();
    cv::cvtColor(crop, gray, cv::COLOR_BGR2GRAY);
    gray.convertTo(faded, CV_8U, 0.5, 64);
    for (int v = 0; v < out.rows; ++v)
      for (int u = 0; u < out.cols; ++u)
        if (!inside.at<std::uint8_t>(v, u)) {
          const std::uint8_t g = faded.at<std::uint8_t>(v, u);
          out.at<cv::Vec3b>(v, u) = cv::Vec3b(g, g, g);
        }
    return out;
  }

  OutputDir out_;
  std::string background_ = "grey";
  int margin_ = 4;
};

}  // namespace

void register_snapshot_writer(Registry& r) { r.node<SnapshotWriter>("io.snapshot"); }

}  // namespace homesight::io
