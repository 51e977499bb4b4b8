// io.washington_rgbd: the Washington RGB-D Object Dataset (Lai et al., ICRA 2011), cropped views
// <category>/<instance>/<instance>_<video>_<frame>_{crop,depthcrop,maskcrop}.png + _loc.txt.
#include <algorithm>
#include <filesystem>
#include <map>
#include <limits>
#include <set>

#include "algorithms/formats/files.h"
#include "algorithms/formats/images.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/sample_table.h"

namespace fs = std::filesystem;

namespace homesight::io {
namespace {

struct WashingtonItem {
  std::string category, instance;
  int video = 0, frame = 0;
  int object_id = -1;  // index of the instance among all instances of the tree
  std::string crop, depth, mask, loc;
};

const std::vector<std::string> kSuffixes = {"_crop.png", "_depthcrop.png", "_maskcrop.png", "_loc.txt"};

std::vector<std::string> subdirs(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory(ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class WashingtonReader : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Reads the Washington RGB-D Object Dataset's cropped views (<category>/<instance>/<instance>_<video>_<frame>_"
        "{crop,depthcrop,maskcrop}.png and _loc.txt) as organized Frames of the crop, back-projected with the crop's "
        "offset in the full image. object_label = instance; meta holds category, instance, video, frame.");
    c.output<Frame>("frame", "the crop as an organized cloud; instance/class label images from the object mask");
    c.param_required("path", ParamType::String, "the dataset root (the directory holding the category folders)");
    c.param_enum("split", "all", {"all", "train", "test"},
                 "the standard leave-sequence-out instance split: train = videos 1 and 4, test = video 2");
    c.param_list("categories", Json::array(), "keep only these categories (empty = all)");
    c.param_list("instances", Json::array(), "keep only these instances, e.g. apple_1 (empty = all)");
    c.param_int("frame_step", 1, "keep every n-th frame of a video (frames 1, 1+n, ...); Lai et al. use 5").min(1);
    c.param_bool("apply_mask", true, "points outside the object mask become NaN");
    c.param_float("fx", 570.3, "focal length of the full 640x480 image (the dataset toolbox's constant)")
        .unit("px")
        .min(1e-6);
    c.param_float("fy", 570.3, "focal length in y (the dataset toolbox's constant)").unit("px").min(1e-6);
    c.param_float("cx", 320.0, "principal point x in the toolbox's convention (x = (u + loc_x - cx) z / fx, u 0-based)")
        .unit("px");
    c.param_float("cy", 240.0, "principal point y in the toolbox's convention").unit("px");
    c.param_float("depth_scale", 1000.0, "depth image units per metre (the dataset stores millimetres)")
        .unit("1/m")
        .min(1e-9);
  }

  void configure(const Params& p) override {
    root_ = p.string("path");
    split_ = p.string("split");
    categories_ = p.strings("categories");
    instances_ = p.strings("instances");
    frame_step_ = int(p.integer("frame_step"));
    apply_mask_ = p.flag("apply_mask");
    k_.fx = p.number("fx"), k_.fy = p.number("fy"), k_.cx = p.number("cx"), k_.cy = p.number("cy");
    depth_scale_ = p.number("depth_scale");
  }

  std::vector<SampleInfo> enumerate() override {
    if (!files::is_directory(root_))
      throw config_error("Washington RGB-D root " + root_ +
                         (files::exists(root_) ? " is not a directory" : " does not exist"))
          .param("path");
    // Every instance of the tree, for stable object ids whatever the filters.
    std::vector<std::pair<std::string, std::string>> all;  // (category, instance)
    for (const auto& cat : subdirs(root_))
      for (const auto& inst : subdirs(files::join(root_, cat))) all.emplace_back(cat, inst);
    check_filter("categories", categories_, [&] {
      std::set<std::string> s;
      for (const auto& a : all) s.insert(a.first);
      return std::vector<std::string>(s.begin(), s.end());
    }());
    check_filter("instances", instances_, [&] {
      std::vector<std::string> s;
      for (const auto& a : all) s.push_back(a.second);
      return s;
    }());

    std::vector<WashingtonItem> items;
    std::size_t unparsed = 0;
    for (std::size_t id = 0; id < all.size(); ++id) {
      const auto& [cat, inst] = all[id];
      if (!wanted(categories_, cat) || !wanted(instances_, inst)) continue;
      const std::string dir = files::join(files::join(root_, cat), inst);
      std::map<std::pair<int, int>, WashingtonItem> frames;  // (video, frame) -> files
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        for (std::size_t s = 0; s < kSuffixes.size(); ++s) {
          const std::string& suf = kSuffixes[s];
          if (name.size() <= suf.size() || name.compare(name.size() - suf.size(), suf.size(), suf) != 0) continue;
          int video = 0, frame = 0;
          if (!parse_base(name.substr(0, name.size() - suf.size()), inst, video, frame)) {
            ++unparsed;
            break;
          }
          WashingtonItem& it = frames[{video, frame}];
          it.category = cat, it.instance = inst, it.video = video, it.frame = frame, it.object_id = int(id);
          const std::string base = files::join(dir, name.substr(0, name.size() - suf.size()));
          it.crop = base + kSuffixes[0], it.depth = base + kSuffixes[1], it.mask = base + kSuffixes[2],
          it.loc = base + kSuffixes[3];
          break;
        }
      }
      for (auto& [key, it] : frames)
        if (in_split(it.video) && ((it.frame - 1) % frame_step_ + frame_step_) % frame_step_ == 0)
          items.push_back(std::move(it));
    }
    if (items.empty())
      throw config_error(
          "no Washington RGB-D views under " + root_ + " for split '" + split_ + "'" +
          (categories_.empty() && instances_.empty() ? "" : " and the category/instance filters") +
          (unparsed ? " (" + std::to_string(unparsed) + " files did not match <instance>_<video>_<frame>_crop.png)"
                    : ""))
          .param("path");

    std::vector<SampleInfo> infos;
    for (const auto& it : items) {
      SampleInfo s;
      s.id = it.instance + "_" + std::to_string(it.video) + "_" + std::to_string(it.frame);
      s.sequence = it.instance + "_" + std::to_string(it.video);
      s.view = it.frame;
      s.identity = files::identity(it.crop) + ";" + files::identity(it.depth) + ";" + files::identity(it.mask) + ";" +
                   files::identity(it.loc);
      s.meta["category"] = it.category;
      s.meta["instance"] = it.instance;
      s.meta["video"] = it.video;
      s.meta["frame"] = it.frame;
      s.meta["split"] = it.video == 2 ? "test" : (it.video == 1 || it.video == 4 ? "train" : "other");
      infos.push_back(std::move(s));
    }
    table_.set(infos, std::move(items));
    return infos;
  }

  void process(ProcessContext& ctx) override {
    const WashingtonItem it = table_.find(ctx.sample(), [this] { enumerate(); });
    try {
      const auto [loc_x, loc_y] = read_loc(it.loc);
      const cv::Mat color = images::load_color(it.crop);
      const cv::Mat depth = images::load_depth(it.depth);
      const cv::Mat mask = images::load_mask(it.mask);
      images::require_same_size(color, it.crop, depth, it.depth);
      if (mask.size() != depth.size())
        throw data_error("mask " + it.mask + " is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                         " but depth image " + it.depth + " is " + std::to_string(depth.cols) + "x" +
                         std::to_string(depth.rows));
      Frame f;
      // The crop's pixel (u, v) sits at (u + loc_x, v + loc_y) of the full image in the
      // toolbox's convention, so the crop's principal point is shifted by the crop offset.
      f.intrinsics = k_;
      f.intrinsics.cx = k_.cx - loc_x;
      f.intrinsics.cy = k_.cy - loc_y;
      f.intrinsics.width = depth.cols;
      f.intrinsics.height = depth.rows;
      images::DepthConversion conv;
      conv.scale = depth_scale_;
      auto cloud = images::back_project(color, depth, f.intrinsics, conv);
      const std::size_t n = std::size_t(depth.cols) * std::size_t(depth.rows);
      f.instance_labels.assign(n, 0);
      f.class_labels.assign(n, std::uint8_t(PixelClass::None));
      const float nan = std::numeric_limits<float>::quiet_NaN();
      for (int v = 0; v < mask.rows; ++v)
        for (int u = 0; u < mask.cols; ++u) {
          const std::size_t i = std::size_t(v) * mask.cols + u;
          if (mask.at<std::uint8_t>(v, u) > 0) {
            f.instance_labels[i] = std::uint16_t(it.object_id + 1);
            f.class_labels[i] = std::uint8_t(PixelClass::Object);
          } else if (apply_mask_) {
            auto& p = (*cloud)[i];
            p.x = p.y = p.z = nan;
          }
        }
      f.cloud = cloud;
      f.object_label = it.instance;
      f.object_id = it.object_id;
      ctx.out<Frame>("frame", std::move(f));
    } catch (Error& err) {
      throw err.sample(ctx.sample().id).node(ctx.node());
    }
  }

 private:
  // "<instance>_<video>_<frame>" -> video, frame.
  static bool parse_base(const std::string& base, const std::string& instance, int& video, int& frame) {
    if (base.size() <= instance.size() + 1 || base.compare(0, instance.size() + 1, instance + "_") != 0) return false;
    const std::string rest = base.substr(instance.size() + 1);
    const auto us = rest.find('_');
    long long v = 0, f = 0;
    if (us == std::string::npos || !files::parse_int(rest.substr(0, us), v) ||
        !files::parse_int(rest.substr(us + 1), f))
      return false;
    video = int(v), frame = int(f);
    return true;
  }

  // The crop's top-left corner in the full image: "x,y" (or "x y").
  static std::pair<double, double> read_loc(const std::string& path) {
    if (!files::exists(path)) throw data_error("missing crop location file " + path);
    const auto lines = files::read_lines(path);
    for (std::size_t ln = 0; ln < lines.size(); ++ln) {
      const auto t = files::tokens(lines[ln]);
      if (t.empty()) continue;
      double x = 0, y = 0;
      if (t.size() != 2 || !files::parse_double(t[0], x) || !files::parse_double(t[1], y))
        throw data_error(path + ":" + std::to_string(ln + 1) + ": expected the crop's top-left corner 'x,y', found '" +
                         lines[ln] + "'");
      return {x, y};
    }
    throw data_error(path + ": empty crop location file (expected 'x,y')");
  }

  static bool wanted(const std::vector<std::string>& filter, const std::string& name) {
    return filter.empty() || std::find(filter.begin(), filter.end(), name) != filter.end();
  }

  void check_filter(const std::string& param, const std::vector<std::string>& filter,
                    const std::vector<std::string>& known) const {
    for (const auto& f : filter)
      if (std::find(known.begin(), known.end(), f) == known.end())
        throw config_error("no " + std::string(param == "categories" ? "category" : "instance") + " '" + f +
                           "' under " + root_ + did_you_mean(f, known))
            .param(param);
  }

  bool in_split(int video) const {
    if (split_ == "train") return video == 1 || video == 4;
    if (split_ == "test") return video == 2;
    return true;
  }

  std::string root_, split_;
  std::vector<std::string> categories_, instances_;
  int frame_step_ = 1;
  bool apply_mask_ = true;
  Intrinsics k_;
  double depth_scale_ = 1000.0;
  SampleTable<WashingtonItem> table_;
};

}  // namespace

void register_washington_reader(Registry& r) { r.node<WashingtonReader>("io.washington_rgbd"); }

}  // namespace homesight::io
