// map.semantic — the semantic map of thesis figure 1-2: semantic_map.json, .svg and .png.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "algorithms/map_render.h"
#include "algorithms/multiview_map.h"
#include "algorithms/view_decision.h"
#include "homesight/atomic_file.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "homesight/types/frame.h"
#include "homesight/types/segment.h"
#include "homesight/types/semantic_map.h"

namespace homesight::fusion {
namespace {
namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) { write_file_atomic(path.string(), text); }

// Encoded in memory, written by the atomic writer (which names the OS's reason for a failure).
void write_png(const fs::path& path, const cv::Mat& img) {
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = !img.empty() && cv::imencode(".png", img, bytes);
  } catch (const cv::Exception& e) {
    throw data_error("cannot write " + path.string() + ": " + e.what());
  }
  if (!ok) throw data_error("cannot write " + path.string() + ": the PNG encoder failed");
  write_file_atomic(path.string(), std::string(bytes.begin(), bytes.end()));
}

// The colour image of a segment's bounding box (pixels outside the segment dimmed), BGR.
cv::Mat crop(const Frame& f, const Segment& s) {
  if (!f.cloud || !f.organized() || s.indices.empty()) return {};
  const int w = int(f.cloud->width), h = int(f.cloud->height);
  BoundingBox b = s.bbox;
  if (b.empty()) {
    b = {w, h, -1, -1};
    for (int i : s.indices) {
      const int u = i % w, v = i / w;
      b.x0 = std::min(b.x0, u), b.y0 = std::min(b.y0, v), b.x1 = std::max(b.x1, u), b.y1 = std::max(b.y1, v);
    }
  }
  b.x0 = std::max(b.x0, 0), b.y0 = std::max(b.y0, 0), b.x1 = std::min(b.x1, w - 1), b.y1 = std::min(b.y1, h - 1);
  if (b.empty()) return {};
  cv::Mat img(b.y1 - b.y0 + 1, b.x1 - b.x0 + 1, CV_8UC3);
  std::vector<char> in(std::size_t(img.total()), 0);
  for (int i : s.indices) {
    const int u = i % w, v = i / w;
    if (u >= b.x0 && u <= b.x1 && v >= b.y0 && v <= b.y1) in[std::size_t((v - b.y0) * img.cols + (u - b.x0))] = 1;
  }
  for (int v = b.y0; v <= b.y1; ++v)
    for (int u = b.x0; u <= b.x1; ++u) {
      const auto& p = f.cloud->points[std::size_t(v) * std::size_t(w) + std::size_t(u)];
      const bool mine = in[std::size_t((v - b.y0) * img.cols + (u - b.x0))];
      auto dim = [&](std::uint8_t c) { return mine ? c : std::uint8_t(160 + c / 4); };
      img.at<cv::Vec3b>(v - b.y0, u - b.x0) = {dim(p.b), dim(p.g), dim(p.r)};
    }
  return img;
}

class SemanticMapNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "The semantic map shown to the owner (thesis figure 1-2). Collects, per sequence, the multi-view map "
        "(the last one a multiview node emitted), the robot's trail (camera positions), the floor seen (valid "
        "points within floor_tolerance of floor_height in the map frame, on a cell_size grid) and each object's "
        "best view (the candidate with the most points). Artifacts, per sequence (in <sequence>/ when the run "
        "has several): semantic_map.json (objects: id, label or undecided/unknown, confidence, position, "
        "views, sectors_seen, snapshot path; the trajectory; the floor grid), semantic_map.svg and "
        "semantic_map.png (top-down: floor in grey, the trail in red, each object at its position with a "
        "label box — snapshot, label, confidence, views — placed so that no two boxes overlap) and "
        "snapshots/object_<id>.png. Ordered. results.json: per sequence objects, decided, undecided, unknown, "
        "frames.");
    c.ordered();
    c.input<Frame>("frame", "the frame: camera pose (trail, floor), colours (snapshots)");
    c.input<SemanticMap>("map", "the map after this frame (multiview.position or multiview.sectors `map`)");
    c.input<ViewDecisions>("decisions",
                           "which object each candidate joined (the multiview node's `decisions`), "
                           "for the snapshots")
        .optional();
    c.input<Segments>("segments", "the candidates the decisions refer to, for the snapshots").optional();
    c.param_float("floor_height", 0.0, "height of the floor in the map frame (the simulator's map: z = 0)").unit("m");
    c.param_float("floor_tolerance", 0.05, "points this close to floor_height count as floor seen").unit("m").min(0.0);
    c.param_float("cell_size", 0.05, "side of a floor grid cell").unit("m").range(0.005, 1.0);
    c.param_int("pixel_stride", 4, "every n-th pixel of every n-th row is projected for the floor").range(1, 64);
    c.param_float("pixels_per_metre", 80, "scale of the picture").unit("px/m").range(5, 1000);
    c.param_int("thumbnail", 48, "longest side of an object's snapshot in its label box (0 = none)")
        .unit("px")
        .range(0, 512);
    c.param_int("snapshot_size", 160, "longest side of the snapshot files (0 = as seen)").unit("px").range(0, 4096);
    c.param_string("title", "", "the picture's title (default: semantic map of <sequence>)");
    c.param_enum("unknown_objects", "draw", {"draw", "omit"},
                 "map objects no classifier recognised (background, views never answered): draw them grey, "
                 "labelled unknown, or leave them out of the picture and semantic_map.json");
  }
  void configure(const Params& p) override {
    floor_height_ = p.number("floor_height");
    floor_tol_ = p.number("floor_tolerance");
    cell_ = p.number("cell_size");
    stride_ = int(p.integer("pixel_stride"));
    ppm_ = p.number("pixels_per_metre");
    thumb_ = int(p.integer("thumbnail"));
    snap_size_ = int(p.integer("snapshot_size"));
    title_ = p.string("title");
    omit_unknown_ = p.string("unknown_objects") == "omit";
  }
  void process(ProcessContext& ctx) override {
    const Frame& frame = ctx.in<Frame>("frame");
    const SemanticMap& map = ctx.in<SemanticMap>("map");
    if (!frame.has_pose)
      throw data_error("the frame has no camera pose: the semantic map needs each frame's camera-to-map pose")
          .node(ctx.node())
          .port("frame")
          .sample(ctx.sample().id);
    const std::string seq =
        !map.sequence.empty() ? map.sequence : (ctx.sample().sequence.empty() ? "sequence" : ctx.sample().sequence);
    Seq& st = seqs_[seq];
    st.map = map;
    ++st.frames;
    st.trail.push_back(frame.camera_pose.translation());
    if (frame.cloud) {
      const auto& cloud = *frame.cloud;
      const int w = int(cloud.width), h = int(cloud.height);
      for (int v = 0; v < h; v += (h > 1 ? stride_ : 1))
        for (int u = 0; u < w; u += stride_) {
          const auto& pt = cloud.points[std::size_t(v) * std::size_t(w) + std::size_t(u)];
          if (!std::isfinite(pt.z)) continue;
          const Eigen::Vector3d m = frame.camera_pose * Eigen::Vector3d(pt.x, pt.y, pt.z);
          if (std::abs(m.z() - floor_height_) > floor_tol_) continue;
          st.floor.insert({int(std::floor(m.x() / cell_)), int(std::floor(m.y() / cell_))});
        }
    }
    if (ctx.has("decisions") && ctx.has("segments")) {
      const ViewDecisions& d = ctx.in<ViewDecisions>("decisions");
      const Segments& segs = ctx.in<Segments>("segments");
      for (const ViewDecision& v : d.views) {
        if (v.segment < 0 || std::size_t(v.segment) >= segs.size())
          throw data_error("decision for segment " + std::to_string(v.segment) + " but the frame has " +
                           std::to_string(segs.size()) + " segments: wire the segments the multiview node saw")
              .node(ctx.node())
              .port("segments")
              .sample(ctx.sample().id);
        const Segment& s = segs[std::size_t(v.segment)];
        Snapshot& snap = st.snapshots[v.object];
        if (!snap.image.empty() && s.point_count() <= snap.points) continue;
        cv::Mat img = crop(frame, s);
        if (img.empty()) continue;
        if (snap_size_ > 0 && std::max(img.cols, img.rows) > snap_size_) {
          const double f = double(snap_size_) / double(std::max(img.cols, img.rows));
          cv::resize(img, img, cv::Size(std::max(1, int(img.cols * f)), std::max(1, int(img.rows * f))), 0, 0,
                     cv::INTER_AREA);
        }
        snap = {s.point_count(), img, ctx.sample().id};
      }
    }
  }
  void reset() override { seqs_.clear(); }
  Json report() override {
    Json j = Json::object();
    for (const auto& [name, st] : seqs_) {
      std::size_t decided = 0, undecided = 0, unknown = 0;
      for (const auto& o : st.map.objects) (o.label.empty() ? unknown : o.label == kUndecided ? undecided : decided)++;
      j[name] = {{"frames", st.frames}, {"objects", st.map.objects.size()},
                 {"decided", decided},  {"undecided", undecided},
                 {"unknown", unknown},  {"floor_cells", st.floor.size()}};
    }
    return j;
  }
  void write_artifacts(const std::string& dir) override {
    for (const auto& [name, st] : seqs_)
      write_sequence(seqs_.size() == 1 ? fs::path(dir) : fs::path(dir) / name, name, st);
  }

 private:
  struct Snapshot {
    std::size_t points = 0;
    cv::Mat image;
    std::string sample;
  };
  struct Seq {
    SemanticMap map;
    std::size_t frames = 0;
    std::vector<Eigen::Vector3d> trail;
    std::set<std::pair<int, int>> floor;
    std::map<int, Snapshot> snapshots;
  };

  void write_sequence(const fs::path& base, const std::string& name, const Seq& st) const {
    std::error_code ec;
    fs::create_directories(base / "snapshots", ec);
    if (ec) throw data_error("cannot create " + (base / "snapshots").string() + ": " + ec.message());
    MapPictureInput pic;
    pic.title = title_.empty() ? "semantic map of " + name : title_;
    pic.cell_size = cell_;
    pic.floor_cells.assign(st.floor.begin(), st.floor.end());
    for (const auto& t : st.trail) pic.trail.emplace_back(t.x(), t.y());
    pic.pixels_per_metre = ppm_;
    pic.thumbnail = thumb_;
    Json objects = Json::array();
    for (const MapObject& o : st.map.objects) {
      if (omit_unknown_ && o.label.empty()) continue;
      MapPictureObject po;
      po.id = o.id;
      po.position = o.position.head<2>();
      po.label = label_text(o.label);
      po.kind = o.label.empty()         ? MapLabelKind::Unknown
                : o.label == kUndecided ? MapLabelKind::Undecided
                                        : MapLabelKind::Decided;
      po.confidence = o.label.empty() ? 0.0 : double(o.scores.confidence);
      po.views = o.views;
      Json jo{{"id", o.id},
              {"label", po.label},
              {"confidence", po.confidence},
              {"position", {o.position.x(), o.position.y(), o.position.z()}},
              {"views", o.views}};
      if (o.label == kUndecided) jo["tied"] = o.scores.best();
      if (!o.sector_views.empty()) {
        Json seen = Json::array();
        for (std::size_t s = 0; s < o.sector_views.size(); ++s)
          if (o.sector_views[s]) seen.push_back(s);
        jo["sectors_seen"] = seen;
        jo["sector_views"] = o.sector_views;
      } else {
        jo["sectors_seen"] = nullptr;
      }
      auto it = st.snapshots.find(o.id);
      if (it != st.snapshots.end() && !it->second.image.empty()) {
        const std::string rel = "snapshots/object_" + std::to_string(o.id) + ".png";
        write_png(base / rel, it->second.image);
        po.snapshot = it->second.image;
        po.snapshot_path = rel;
        jo["snapshot"] = rel;
        jo["snapshot_sample"] = it->second.sample;
      } else {
        jo["snapshot"] = nullptr;
      }
      jo["scores"] = to_json(o.scores);
      pic.objects.push_back(std::move(po));
      objects.push_back(std::move(jo));
    }
    Json trail = Json::array();
    for (const auto& t : st.trail) trail.push_back({t.x(), t.y(), t.z()});
    const MapPicture drawn = draw_map(pic);
    Json j{{"format", "homesight-semantic-map"},
           {"version", 1},
           {"sequence", name},
           {"frames", st.frames},
           {"objects", std::move(objects)},
           {"trajectory", std::move(trail)},
           {"floor", {{"cell_size", cell_}, {"cells", st.floor.size()}, {"height", floor_height_}}},
           {"picture",
            {{"svg", "semantic_map.svg"},
             {"png", "semantic_map.png"},
             {"width", drawn.png.cols},
             {"height", drawn.png.rows}}}};
    write_text(base / "semantic_map.json", j.dump(2) + "\n");
    write_text(base / "semantic_map.svg", drawn.svg);
    write_png(base / "semantic_map.png", drawn.png);
  }

  double floor_height_ = 0, floor_tol_ = 0.05, cell_ = 0.05, ppm_ = 80;
  int stride_ = 4, thumb_ = 48, snap_size_ = 160;
  bool omit_unknown_ = false;
  std::string title_;
  std::map<std::string, Seq> seqs_;
};

}  // namespace

void register_semantic_map(Registry& r) { r.node<SemanticMapNode>("map.semantic"); }

}  // namespace homesight::fusion
