// io.rgbd: registered colour + depth image pairs (TUM RGB-D, slambook, 7-Scenes, plain folders,
// or one explicit pair) back-projected into organized Frames, with camera poses when known.
#include "algorithms/formats/files.h"
#include "algorithms/formats/images.h"
#include "algorithms/formats/rgbd_layouts.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/sample_table.h"

namespace homesight::io {
namespace {

class RgbdReader : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Reads registered colour + depth image pairs as organized Frames (back-projection through the pinhole "
        "intrinsics; NaN where depth is 0 or outside [min_depth, max_depth]). Layouts: TUM RGB-D (rgb.txt, depth.txt, "
        "groundtruth.txt), slambook (color/N.png, depth/N.pgm, pose.txt), 7-Scenes (frame-XXXXXX.color.png, "
        ".depth.png, "
        ".pose.txt), a plain folder of X.png + X_depth.png, or one pair given by color and depth.");
    c.output<Frame>("frame",
                    "organized XYZRGBA cloud, intrinsics, camera-to-world pose when the layout has one, timestamp");
    c.param_string("path", "", "the sequence directory (not needed when color and depth name one pair)");
    c.param_enum("layout", "auto", {"auto", "tum", "slambook", "sevenscenes", "pairs"},
                 "directory layout; auto: rgb.txt+depth.txt = tum, color/+depth/ = slambook, frame-*.color.png = "
                 "sevenscenes, else pairs");
    c.param_string("color", "", "one colour image (with depth): read just this pair");
    c.param_string("depth", "", "the depth image of the pair given by color (16-bit PNG/PGM)");
    c.param_float(
         "depth_scale", 0.0,
         "depth image units per metre; 0 = the layout's default (tum 5000, slambook/sevenscenes/pairs 1000 = mm)")
        .unit("1/m")
        .min(0);
    c.param_float("fx", 525.0, "focal length in x (Kinect v1 default, thesis §3.2)").unit("px").min(1e-6);
    c.param_float("fy", 525.0, "focal length in y (Kinect v1 default, thesis §3.2)").unit("px").min(1e-6);
    c.param_float("cx", 319.5, "principal point x (Kinect v1 default, thesis §3.2)").unit("px");
    c.param_float("cy", 239.5, "principal point y (Kinect v1 default, thesis §3.2)").unit("px");
    c.param_float("min_depth", 0.0, "depths below this become NaN").unit("m").min(0);
    c.param_float("max_depth", 0.0, "depths above this become NaN; 0 = no limit").unit("m").min(0);
    c.param_float("max_dt", 0.02,
                  "TUM: largest time difference between a colour image and its depth image or ground-truth pose "
                  "(associate.py's default)")
        .unit("s")
        .min(0);
  }

  void configure(const Params& p) override {
    path_ = p.string("path");
    layout_param_ = p.string("layout");
    color_ = p.string("color");
    depth_ = p.string("depth");
    depth_scale_ = p.number("depth_scale");
    k_.fx = p.number("fx"), k_.fy = p.number("fy"), k_.cx = p.number("cx"), k_.cy = p.number("cy");
    min_depth_ = p.number("min_depth");
    max_depth_ = p.number("max_depth");
    max_dt_ = p.number("max_dt");
  }

  std::vector<SampleInfo> enumerate() override {
    auto entries = list();
    for (auto& e : entries) {
      e.depth_scale = scale_;
      if (layout_ == rgbd::Layout::SevenScenes) e.invalid_depth = 65535;  // 7-Scenes marks holes so
    }
    std::vector<SampleInfo> infos;
    for (const auto& e : entries) {
      SampleInfo s;
      s.id = e.id;
      s.sequence = e.sequence;
      s.view = e.view;
      s.identity = files::identity(e.color) + ";" + files::identity(e.depth) + ";" +
                   (e.pose_file.empty() ? e.pose_text : files::identity(e.pose_file)) + ";scale " +
                   std::to_string(scale_);
      s.meta["color"] = e.color;
      s.meta["depth"] = e.depth;
      s.meta["layout"] = rgbd::layout_name(layout_);
      if (e.timestamp != 0.0) s.meta["timestamp"] = e.timestamp;
      infos.push_back(std::move(s));
    }
    table_.set(infos, std::move(entries));
    return infos;
  }

  void process(ProcessContext& ctx) override {
    const std::string& id = ctx.sample().id;
    const rgbd::Entry e = table_.find(ctx.sample(), [this] { enumerate(); });
    try {
      if (!e.error.empty()) throw data_error(e.error);
      Frame f;
      // Poses first: a bad pose line is cheaper to report than decoding two images.
      if (!e.pose_file.empty()) {
        poses::Parsed pose = poses::from_matrix_file(e.pose_file);
        if (!pose.ok()) throw data_error(pose.error);
        f.camera_pose = pose.pose, f.has_pose = true;
      } else if (e.has_pose) {
        if (!e.pose.ok()) throw data_error(e.pose.error);
        f.camera_pose = e.pose.pose, f.has_pose = true;
      }
      const cv::Mat color = images::load_color(e.color);
      const cv::Mat depth = images::load_depth(e.depth);
      images::require_same_size(color, e.color, depth, e.depth);
      images::DepthConversion conv;
      conv.scale = e.depth_scale;
      conv.min_depth = min_depth_;
      conv.max_depth = max_depth_;
      conv.invalid = e.invalid_depth;
      f.intrinsics = k_;
      f.intrinsics.width = depth.cols;
      f.intrinsics.height = depth.rows;
      f.cloud = images::back_project(color, depth, f.intrinsics, conv);
      f.timestamp = e.timestamp;
      ctx.out<Frame>("frame", std::move(f));
    } catch (Error& err) {
      throw err.sample(id).node(ctx.node());
    }
  }

 private:
  std::vector<rgbd::Entry> list() {
    if (color_.empty() != depth_.empty())
      throw config_error("set both color and depth to read one pair (only " +
                         std::string(color_.empty() ? "depth" : "color") + " is set)")
          .param(color_.empty() ? "color" : "depth");
    const bool single = !color_.empty();
    if (single && !path_.empty())
      throw config_error("set either path (a sequence) or color and depth (one pair), not both").param("path");
    if (single && layout_param_ != "auto" && layout_param_ != "pairs")
      throw config_error("color and depth name one pair: use layout auto or pairs, not " + layout_param_)
          .param("layout");
    if (!single) {
      if (path_.empty())
        throw config_error("set path (a sequence directory) or color and depth (one pair)").param("path");
      if (!files::is_directory(path_))
        throw config_error(
            "path " + path_ +
            (files::exists(path_) ? " is not a directory (for one pair set color and depth)" : " does not exist"))
            .param("path");
    }
    layout_ = single                           ? rgbd::Layout::Pairs
              : layout_param_ == "auto"        ? rgbd::detect(path_)
              : layout_param_ == "tum"         ? rgbd::Layout::Tum
              : layout_param_ == "slambook"    ? rgbd::Layout::Slambook
              : layout_param_ == "sevenscenes" ? rgbd::Layout::SevenScenes
                                               : rgbd::Layout::Pairs;
    scale_ = depth_scale_ > 0 ? depth_scale_ : rgbd::default_depth_scale(layout_);
    if (single) return {rgbd::single_pair(color_, depth_)};
    switch (layout_) {
      case rgbd::Layout::Tum:
        return rgbd::list_tum(path_, max_dt_);
      case rgbd::Layout::Slambook:
        return rgbd::list_slambook(path_);
      case rgbd::Layout::SevenScenes:
        return rgbd::list_sevenscenes(path_);
      case rgbd::Layout::Pairs:
        break;
    }
    return rgbd::list_pairs(path_);
  }

  std::string path_, layout_param_, color_, depth_;
  double depth_scale_ = 0, min_depth_ = 0, max_depth_ = 0, max_dt_ = 0.02;
  Intrinsics k_;
  // Set while listing; process() reads only the entries (it may run on several threads).
  rgbd::Layout layout_ = rgbd::Layout::Pairs;
  double scale_ = 1000.0;
  SampleTable<rgbd::Entry> table_;
};

}  // namespace

void register_rgbd_reader(Registry& r) { r.node<RgbdReader>("io.rgbd"); }

}  // namespace homesight::io
