// io.contact_sheet: tiles one snapshot per sample into a single PNG with a caption each, like the
// thesis' figure 3-11 (the offline database's objects). Each tile is the colour image cropped to
// the sample's object (its instance mask), so it works on io.object_library and io.simulator.
#include <filesystem>
#include <map>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "homesight/atomic_file.h"
#include "homesight/error.h"
#include "nodes/simulator_nodes.h"

namespace homesight::io::sim {

namespace {

class ContactSheet : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Tiles a snapshot of each sample's object (colour image cropped to its instance mask) into one "
        "captioned PNG, in sample order.");
    c.input<Frame>("frame", "a frame with object_id and instance labels");
    c.param_required("path", ParamType::String, "the PNG to write");
    c.param_int("columns", 8, "tiles per row").range(1, 64);
    c.param_int("tile", 160, "tile size").range(32, 1024).unit("px");
  }

  void configure(const Params& p) override {
    path_ = p.string("path");
    columns_ = static_cast<int>(p.integer("columns"));
    tile_ = static_cast<int>(p.integer("tile"));
  }

  void reset() override {
    std::lock_guard<std::mutex> lock(mutex_);
    tiles_.clear();
    written_ = false;
  }

  void process(ProcessContext& ctx) override {
    const Frame& f = ctx.in<Frame>("frame");
    if (!f.organized()) throw data_error("io.contact_sheet needs an organized frame").sample(ctx.sample().id);
    const int W = static_cast<int>(f.cloud->width), H = static_cast<int>(f.cloud->height);
    cv::Mat colour(H, W, CV_8UC3);
    for (int i = 0; i < W * H; ++i) {
      const auto& p = f.cloud->points[static_cast<std::size_t>(i)];
      colour.data[3 * i] = p.b, colour.data[3 * i + 1] = p.g, colour.data[3 * i + 2] = p.r;
    }
    // Crop to the object's mask (with a margin), or keep the whole image without one.
    cv::Rect box(0, 0, W, H);
    if (f.object_id >= 0 && f.instance_labels.size() == static_cast<std::size_t>(W * H)) {
      int x0 = W, y0 = H, x1 = -1, y1 = -1;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          if (f.instance_labels[static_cast<std::size_t>(y * W + x)] == f.object_id + 1)
            x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      if (x1 >= x0) {
        const int side = std::max(x1 - x0, y1 - y0) * 12 / 10 + 8;
        const int cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
        box = cv::Rect(cx - side / 2, cy - side / 2, side, side) & cv::Rect(0, 0, W, H);
      }
    }
    cv::Mat tile(tile_, tile_, CV_8UC3, cv::Scalar(255, 255, 255));
    const int caption = 22;
    const double s =
        std::min(static_cast<double>(tile_ - 4) / box.width, static_cast<double>(tile_ - caption - 4) / box.height);
    cv::Mat scaled;
    cv::resize(colour(box), scaled,
               cv::Size(std::max(1, static_cast<int>(box.width * s)), std::max(1, static_cast<int>(box.height * s))), 0,
               0, cv::INTER_AREA);
    scaled.copyTo(tile(cv::Rect((tile_ - scaled.cols) / 2, 2, scaled.cols, scaled.rows)));
    std::string text = f.object_id >= 0 ? std::to_string(f.object_id) + " " + f.object_label : ctx.sample().id;
    double font = 0.36;
    int base = 0;
    while (font > 0.22 && cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, 1, &base).width > tile_ - 4)
      font -= 0.02;
    const int tw = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, 1, &base).width;
    cv::putText(tile, text, cv::Point(std::max(2, (tile_ - tw) / 2), tile_ - 7), cv::FONT_HERSHEY_SIMPLEX, font,
                cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    std::lock_guard<std::mutex> lock(mutex_);
    tiles_[ctx.sample().index] = tile;
    written_ = false;
  }

  void write_artifacts(const std::string&) override { write(); }
  Json report() override {
    write();
    std::lock_guard<std::mutex> lock(mutex_);
    return {{"path", path_}, {"tiles", tiles_.size()}};
  }

 private:
  void write() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (written_ || tiles_.empty()) return;
    const int n = static_cast<int>(tiles_.size());
    const int cols = std::min(columns_, n), rows = (n + cols - 1) / cols;
    cv::Mat sheet(rows * tile_, cols * tile_, CV_8UC3, cv::Scalar(255, 255, 255));
    int k = 0;
    for (const auto& [index, tile] : tiles_) {
      tile.copyTo(sheet(cv::Rect((k % cols) * tile_, (k / cols) * tile_, tile_, tile_)));
      ++k;
    }
    std::vector<unsigned char> bytes;
    if (!cv::imencode(".png", sheet, bytes)) throw data_error("cannot write " + path_ + ": the PNG encoder failed");
    write_file_atomic(path_, std::string(bytes.begin(), bytes.end()));
    written_ = true;
  }

  std::string path_;
  int columns_ = 8, tile_ = 160;
  std::mutex mutex_;
  std::map<std::size_t, cv::Mat> tiles_;
  bool written_ = false;
};

}  // namespace

void register_contact_sheet(Registry& r) { r.node<ContactSheet>("io.contact_sheet"); }

}  // namespace homesight::io::sim
