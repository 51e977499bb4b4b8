// map.walls — object candidates lying on a wall of the floor map built from many views, dropped.
#include <array>
#include <cctype>
#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/map_walls.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/segment.h"

namespace homesight::fusion {
namespace {
namespace fs = std::filesystem;

// Ground truth of a candidate (simulator frames): what most of its tested points show.
enum Truth { kObject, kWall, kOther, kFloor, kMixed, kNone, kTruths };
constexpr std::array<const char*, kTruths> kTruthNames{"object", "wall", "other", "floor", "mixed", "none"};

std::string file_stem(const std::string& s) {
  std::string out = s;
  for (char& ch : out)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.')) ch = '_';
  return out.empty() ? "map" : out;
}

void write_png(const fs::path& path, const cv::Mat& img) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), img);
  } catch (const cv::Exception& e) {
    throw data_error("cannot write " + path.string() + ": " + e.what());
  }
  if (!ok) throw data_error("cannot write " + path.string());
}

class MapWallsNode : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Drops the object candidates that lie on a wall of the floor map built from many views (the thesis' "
        "proposal, §7.2), for the wall pieces and flat fixtures that per-frame wall removal (§4.3.2) leaves. Per "
        "sequence it accumulates a 2-D grid on the floor of every pixel_stride-th point of each frame: a cell is "
        "seen when min_hits points fell in it, occupied when enough of them stand between min_height and "
        "max_height above the floor. Walls are straight runs of occupied cells at least min_length long (gaps "
        "up to max_gap, within a band `thickness` wide) beyond which nothing was seen (the edge of the observed "
        "room; a large object's face has its body or the floor behind it) and whose top was not seen (a wall "
        "rises out of the view; the camera sees over a sofa's back), refitted as cells accumulate. A candidate "
        "is dropped when on_wall_fraction of its points (floor-projected) lie within on_wall_distance of a wall: "
        "a piece of wall or a flat thing on it; an object standing against a wall reaches into the room and "
        "stays. The map frame stands on the floor: fixed by the first frame of the sequence with a valid `plane` "
        "(z up, x along the world's x laid on the floor, so a world that stands on the floor keeps its axes), "
        "or, with `plane` unconnected, the pose's own frame (z up, floor at z = 0: the simulator's, or "
        "map.align_to_floor's output). A frame without a pose is a map of its own (its camera frame and floor). "
        "Ordered. results.json: per map the walls (ends in the frame's map frame, length, cells), candidates and "
        "dropped, and with the simulator's class images the candidates and drops by what they show (object, "
        "wall, other = clutter, floor, mixed, none). Artifacts: <map>.png per map, top-down (seen light grey, "
        "occupied dark, walls red, the trail blue).");
    c.ordered();
    c.input<Frame>("frame",
                   "organized cloud (camera frame) and its camera pose (camera-to-map; without one the "
                   "frame is mapped alone); its class and instance images, when present, give the "
                   "ground-truth counts in results.json");
    c.input<Segments>("segments", "the frame's object candidates (indices into the frame's cloud)");
    c.input<Plane>("plane",
                   "the floor in this frame's camera frame (segmentation.calibrate_floor or "
                   "segmentation.geometric `plane`): fixes the map frame on the sequence's first valid "
                   "one and gives each frame's point heights; unconnected: the pose's frame is z-up "
                   "with the floor at z = 0")
        .optional();
    c.output<Segments>("segments", "the candidates not on a wall, in their input order");
    c.output<Segments>("dropped", "the candidates on a wall, in their input order");
    c.output<MapWalls>("walls",
                       "the walls of this frame's map after it: ends on the floor in the frame's map frame "
                       "(the camera frame for a frame without a pose), length, cells");
    c.param_float("cell_size", 0.05, "side of a floor map cell").unit("m").range(0.01, 0.5);
    c.param_int("pixel_stride", 6, "every n-th pixel of every n-th row of each frame is mapped (cost)").range(1, 64);
    c.param_float("max_range", 6.0,
                  "points farther than this from the camera are not mapped (Kinect depth noise "
                  "grows with the square of the distance)")
        .unit("m")
        .range(0.5, 50.0);
    c.param_float("min_height", 0.05,
                  "points at least this high above the floor occupy their cell (lower: floor, "
                  "cords)")
        .unit("m")
        .range(0.0, 5.0);
    c.param_float("max_height", 2.5, "points at most this high above the floor occupy their cell (higher: ceiling)")
        .unit("m")
        .range(0.0, 10.0);
    c.param_int("min_hits", 3, "points (over all frames) a cell needs to count as seen, or as occupied")
        .range(1, 1000000);
    c.param_float("occupied_share", 0.2,
                  "a cell is occupied only when this share of its points is in the height "
                  "band (far floor points scatter a few centimetres up)")
        .range(0.0, 1.0);
    c.param_float("min_length", 1.2,
                  "shortest wall: a straight run of occupied cells at least this long (a robot "
                  "driving along a wall sees some of it over little more than 1.5 m)")
        .unit("m")
        .range(0.1, 100.0);
    c.param_float("max_gap", 0.3, "longest gap within a wall's run (occlusions, doors); longer gaps split it")
        .unit("m")
        .min(0.0);
    c.param_float("thickness", 0.15, "width of the band of cells a wall's run is gathered from (noise, pose error)")
        .unit("m")
        .range(0.01, 2.0);
    c.param_float("behind_depth", 0.3, "depth of the strip beyond a wall checked for anything seen")
        .unit("m")
        .range(0.0, 5.0);
    c.param_float("max_seen_behind", 0.2,
                  "a run is cut where something was seen in the strip behind it for longer "
                  "than max_gap (a doorway); a piece is a wall only when that happens along "
                  "at most this share of it (the less seen side is behind)")
        .range(0.0, 1.0);
    c.param_float("top_margin", 0.2,
                  "a cell's top is seen when its highest point is this far below the highest "
                  "the view reached over it (organized frames)")
        .unit("m")
        .min(0.0);
    c.param_float("max_topped", 0.5,
                  "a run is a wall only when at most this share of its cells had their top seen "
                  "(a wall rises out of the view or to max_height; the camera sees over a sofa's "
                  "back or a table)")
        .range(0.0, 1.0);
    c.param_int("max_walls", 32, "most walls per map").range(1, 10000);
    c.param_float("on_wall_distance", 0.10, "a candidate's point this close to a wall (floor-projected) lies on it")
        .unit("m")
        .min(0.0);
    c.param_float("on_wall_fraction", 0.8,
                  "a candidate is dropped when at least this share of its points lies on "
                  "walls; an object against a wall reaches farther into the room")
        .range(0.0, 1.0);
    c.param_int("candidate_points", 500, "points tested per candidate, evenly subsampled (cost)").range(1, 10000000);
    c.param_float("refit_change", 0.02,
                  "the walls are refitted once this share of the occupied cells changed since "
                  "the last fit (0: after every frame that changed any; cost)")
        .range(0.0, 1.0);
    c.param_bool("pictures", true, "write <map>.png per map into the node's artifacts");
  }

  void configure(const Params& p) override {
    cfg_.cell_size = p.number("cell_size");
    cfg_.pixel_stride = int(p.integer("pixel_stride"));
    cfg_.max_range = p.number("max_range");
    cfg_.min_height = p.number("min_height");
    cfg_.max_height = p.number("max_height");
    cfg_.min_hits = int(p.integer("min_hits"));
    cfg_.occupied_share = p.number("occupied_share");
    cfg_.min_length = p.number("min_length");
    cfg_.max_gap = p.number("max_gap");
    cfg_.thickness = p.number("thickness");
    cfg_.behind_depth = p.number("behind_depth");
    cfg_.max_seen_behind = p.number("max_seen_behind");
    cfg_.top_margin = p.number("top_margin");
    cfg_.max_topped = p.number("max_topped");
    cfg_.max_walls = int(p.integer("max_walls"));
    cfg_.on_wall_distance = p.number("on_wall_distance");
    cfg_.on_wall_fraction = p.number("on_wall_fraction");
    cfg_.candidate_points = int(p.integer("candidate_points"));
    cfg_.refit_change = p.number("refit_change");
    pictures_ = p.flag("pictures");
    if (cfg_.min_height >= cfg_.max_height)
      throw config_error("min_height (" + std::to_string(cfg_.min_height) + " m) must be below max_height (" +
                         std::to_string(cfg_.max_height) + " m)")
          .node(p.node())
          .param("min_height");
  }

  void process(ProcessContext& ctx) override {
    const Frame& frame = ctx.in<Frame>("frame");
    const Segments& segs = ctx.in<Segments>("segments");
    if (!frame.cloud) throw data_error("the frame has no cloud").node(ctx.node()).port("frame").sample(ctx.sample().id);
    const bool plane_wired = ctx.has("plane");
    std::optional<Eigen::Vector4d> floor;
    if (plane_wired) {
      const Plane& pl = ctx.in<Plane>("plane");
      Eigen::Vector4d f = pl.coefficients.cast<double>();
      const double len = f.head<3>().norm();
      if (pl.valid && len > 1e-9 && std::isfinite(f[3])) {
        f /= len;
        if (f[3] < 0) f = -f;  // normal towards the camera: n·p + d is the height above the floor
        floor = f;
      }
    }
    const Eigen::Isometry3d pose = frame.has_pose ? frame.camera_pose : Eigen::Isometry3d::Identity();
    // Frames without a pose cannot be related to each other: each is a map of its own.
    const std::string key =
        frame.has_pose ? (ctx.sample().sequence.empty() ? "sequence" : ctx.sample().sequence) : ctx.sample().id;
    std::unique_ptr<MapState> single;
    MapState* st = nullptr;
    if (frame.has_pose) {
      auto it = maps_.find(key);
      if (it == maps_.end()) it = maps_.emplace(key, MapState(cfg_)).first;
      st = &it->second;
    } else {
      single = std::make_unique<MapState>(cfg_);
      st = single.get();
    }
    if (!st->world_to_map) {
      if (!plane_wired)
        st->world_to_map = Eigen::Isometry3d::Identity();
      else if (floor)
        st->world_to_map = level_frame(*floor, pose);
    }
    MapWalls out_walls;
    out_walls.map = key;
    ++st->frames;
    if (!st->world_to_map) {
      // No floor yet: nothing to stand a map on, so nothing is dropped.
      ++st->frames_without_floor;
      st->candidates += segs.size();
      finish(ctx, st, single, key);
      ctx.out("segments", segs);
      ctx.out("dropped", Segments{});
      ctx.out("walls", std::move(out_walls));
      return;
    }
    const Eigen::Isometry3d camera_to_map = *st->world_to_map * pose;
    st->map.add_frame(*frame.cloud, camera_to_map, floor, frame.organized() ? &frame.intrinsics : nullptr);
    const std::vector<Wall>& walls = st->map.walls();

    Segments kept, dropped;
    const auto& pts = frame.cloud->points;
    const bool truth = !frame.class_labels.empty() && frame.class_labels.size() == pts.size();
    std::vector<Eigen::Vector2d> xy;
    for (const Segment& s : segs) {
      const std::size_t n = s.indices.size();
      const std::size_t step =
          std::max<std::size_t>(1, (n + std::size_t(cfg_.candidate_points) - 1) / std::size_t(cfg_.candidate_points));
      xy.clear();
      std::array<std::size_t, 5> classes{};
      std::map<std::uint16_t, std::size_t> instances;
      for (std::size_t i = 0; i < n; i += step) {
        const int idx = s.indices[i];
        if (idx < 0 || std::size_t(idx) >= pts.size())
          throw data_error("segment index " + std::to_string(idx) + " outside the frame's " +
                           std::to_string(pts.size()) + " points: wire the segments of this frame")
              .node(ctx.node())
              .port("segments")
              .sample(ctx.sample().id);
        const auto& p = pts[std::size_t(idx)];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        xy.push_back((camera_to_map * Eigen::Vector3d(p.x, p.y, p.z)).head<2>());
        if (truth) {
          ++classes[std::min<std::size_t>(frame.class_labels[std::size_t(idx)], 4)];
          if (std::size_t(idx) < frame.instance_labels.size() && frame.instance_labels[std::size_t(idx)] > 0)
            ++instances[frame.instance_labels[std::size_t(idx)]];
        }
      }
      const bool on_wall = !xy.empty() && !walls.empty() && st->map.on_wall_share(xy) >= cfg_.on_wall_fraction;
      (on_wall ? dropped : kept).push_back(s);
      ++st->candidates;
      st->dropped += on_wall;
      if (truth) {
        const std::size_t total = classes[0] + classes[1] + classes[2] + classes[3] + classes[4];
        std::size_t most = 0;
        for (const auto& [id, count] : instances) most = std::max(most, count);
        Truth t = kNone;
        if (total && 2 * most >= total) {
          t = kObject;
        } else if (total) {
          const auto best = std::size_t(std::max_element(classes.begin(), classes.end()) - classes.begin());
          const Truth by_class[5] = {kNone, kFloor, kWall, kMixed, kOther};
          t = by_class[best];
        }
        ++st->truth[t][0];
        st->truth[t][1] += on_wall;
        st->has_truth = true;
      }
    }
    const Eigen::Isometry3d map_to_world = st->world_to_map->inverse();
    for (const Wall& w : walls) {
      MapWall m;
      m.a = map_to_world * Eigen::Vector3d(w.a.x(), w.a.y(), 0.0);
      m.b = map_to_world * Eigen::Vector3d(w.b.x(), w.b.y(), 0.0);
      m.length = w.length();
      m.cells = w.cells;
      out_walls.walls.push_back(m);
    }
    st->last = out_walls;
    finish(ctx, st, single, key);
    ctx.out("segments", std::move(kept));
    ctx.out("dropped", std::move(dropped));
    ctx.out("walls", std::move(out_walls));
  }

  void reset() override {
    maps_.clear();
    singles_.clear();
  }

  Json report() override {
    Json by_map = Json::object();
    std::size_t frames = 0, candidates = 0, dropped = 0, no_floor = 0;
    std::array<std::array<std::size_t, 2>, kTruths> truth{};
    bool has_truth = false;
    auto add = [&](const std::string& name, const Summary& s) {
      by_map[name] = s.json();
      frames += s.frames, candidates += s.candidates, dropped += s.dropped, no_floor += s.frames_without_floor;
      for (int t = 0; t < kTruths; ++t) truth[t][0] += s.truth[t][0], truth[t][1] += s.truth[t][1];
      has_truth = has_truth || s.has_truth;
    };
    for (auto& [name, st] : maps_) {
      st.refresh();
      add(name, st);
    }
    for (const auto& [name, s] : singles_) add(name, s);
    Json j{{"maps", by_map.size()}, {"frames", frames}, {"candidates", candidates}, {"dropped", dropped}};
    if (no_floor) j["frames_without_floor"] = no_floor;
    if (has_truth) j["truth"] = truth_json(truth);
    j["by_map"] = std::move(by_map);
    return j;
  }

  void write_artifacts(const std::string& dir) override {
    if (!pictures_) return;
    for (auto& [name, st] : maps_) {
      st.map.walls();
      write_png(fs::path(dir) / (file_stem(name) + ".png"), st.map.picture());
    }
  }

 private:
  // What the report keeps of a map.
  struct Summary {
    std::size_t frames = 0, frames_without_floor = 0, candidates = 0, dropped = 0, occupied_cells = 0, fits = 0;
    std::array<std::array<std::size_t, 2>, kTruths> truth{};  // per kind: candidates, dropped
    bool has_truth = false;
    MapWalls last;
    Json json() const {
      Json walls = Json::array();
      for (const MapWall& w : last.walls)
        walls.push_back({{"a", {w.a.x(), w.a.y(), w.a.z()}},
                         {"b", {w.b.x(), w.b.y(), w.b.z()}},
                         {"length", w.length},
                         {"cells", w.cells}});
      Json j{{"frames", frames}, {"candidates", candidates}, {"dropped", dropped}, {"occupied_cells", occupied_cells},
             {"fits", fits},     {"walls", std::move(walls)}};
      if (frames_without_floor) j["frames_without_floor"] = frames_without_floor;
      if (has_truth) j["truth"] = truth_json(truth);
      return j;
    }
  };
  struct MapState : Summary {
    explicit MapState(const WallMapConfig& c) : map(c) {}
    WallMap map;
    std::optional<Eigen::Isometry3d> world_to_map;
    void refresh() {
      occupied_cells = map.occupied_cells();
      fits = map.fits();
    }
  };

  static Json truth_json(const std::array<std::array<std::size_t, 2>, kTruths>& t) {
    Json j = Json::object();
    for (int k = 0; k < kTruths; ++k)
      if (t[k][0]) j[kTruthNames[std::size_t(k)]] = {{"candidates", t[k][0]}, {"dropped", t[k][1]}};
    return j;
  }

  // A frame without a pose: its picture now, its summary kept, its grid let go.
  void finish(ProcessContext& ctx, MapState* st, std::unique_ptr<MapState>& single, const std::string& key) {
    if (!single) return;
    st->refresh();
    if (pictures_ && st->world_to_map)
      write_png(fs::path(ctx.artifact_dir()) / (file_stem(key) + ".png"), st->map.picture());
    singles_[key] = static_cast<const Summary&>(*st);
  }

  WallMapConfig cfg_;
  bool pictures_ = true;
  // Ordered: one sample at a time, so no lock.
  std::map<std::string, MapState> maps_;    // by sequence
  std::map<std::string, Summary> singles_;  // frames without a pose, by sample id
};

}  // namespace

void register_map_walls(Registry& r) {
  r.type<MapWalls>("The walls of a floor map (map.walls): ends on the floor in the frame's map frame, length, cells",
                   [](const MapWalls& w) { return to_json(w); });
  r.node<MapWallsNode>("map.walls");
}

}  // namespace homesight::fusion
