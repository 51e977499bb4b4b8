// io.simulator: the simulated Kinect home as a source node (renders on the fly).
// io.object_library: the 52 objects as samples (metadata + a studio snapshot each), so other
// code can enumerate the library through the registry.
#include <cmath>
#include <memory>
#include <unordered_map>

#include "homesight/error.h"
#include "homesight/types/frame.h"
#include "nodes/simulator_nodes.h"
#include "algorithms/simulator/object_library.h"
#include "algorithms/simulator/presets.h"

namespace homesight::io::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

class SimulatorSource : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc(
        "The simulated Kinect home (docs/simulator.md): renders the offline database (each object alone, 6 viewing "
        "angles, 1-4 m), the online tour of a room, or the segmentation scenes, with ground truth. "
        "Deterministic for a seed, whatever the thread count.");
    c.output<Frame>("frame", "organized cloud (camera frame, NaN where invalid), pose and ground truth");
    c.param_enum("preset", "offline", {"offline", "online", "segmentation"},
                 "which dataset: offline (thesis §3.3), online (§3.4), segmentation (§4.4)");
    c.param_int("seed", 1, "seed of everything random in the dataset").min(0);
    c.param_int("view_seed", -1,
                "offline and online: seed of what differs from view to view (sensor noise, pose and lamp jitter) "
                "while `seed` keeps the recording (room, lighting, object placement); -1 = seed. Held-out views "
                "of one recording, as the thesis' offline test: the training's seed, another view_seed")
        .min(-1);
    c.param_enum("scale", "small", {"small", "full"},
                 "small for tests (offline 12x6x5, online 8 objects / 40 frames, 10 scenes) or full "
                 "(52x6x70, 23 objects / 150 frames, 70 scenes)");
    c.param_int("objects", -1,
                "offline: objects; online: objects in the room; segmentation: most objects per scene "
                "(-1 = the scale's default)")
        .min(-1);
    c.param_int("per_angle", -1, "offline: views per viewing angle (-1 = the scale's default)").min(-1);
    c.param_int("frames", -1, "online: frames; segmentation: scenes (-1 = the scale's default)").min(-1);
    c.param_float("frame_interval", 0.5, "online: time between frames").min(0.01).unit("s");
    declare_sensor_params(c);
    // Not cacheable: rendering (~40 ms) is cheaper than caching 10 MB per frame.
  }

  void configure(const Params& p) override {
    SimConfig cfg;
    cfg.preset = p.string("preset");
    cfg.seed = static_cast<std::uint64_t>(p.integer("seed"));
    cfg.view_seed = p.integer("view_seed");
    cfg.scale = p.string("scale");
    cfg.objects = static_cast<int>(p.integer("objects"));
    cfg.per_angle = static_cast<int>(p.integer("per_angle"));
    cfg.frames = static_cast<int>(p.integer("frames"));
    cfg.frame_interval = p.number("frame_interval");
    cfg.sensor = sensor_from_params(p);
    cfg.mount.height = p.number("camera_height");
    cfg.mount.pitch = p.number("camera_pitch");
    try {
      sim_ = std::make_shared<Simulation>(cfg);
    } catch (Error& e) {
      throw e.node(p.node());
    }
    identity_ = "io.simulator/1 " + p.all().dump();
  }

  std::vector<SampleInfo> enumerate() override {
    std::vector<SampleInfo> out;
    out.reserve(sim_->size());
    index_of_.clear();
    for (std::size_t i = 0; i < sim_->size(); ++i) {
      const SamplePlan plan = sim_->plan(i);
      SampleInfo s;
      s.id = plan.id;
      s.sequence = plan.sequence;
      s.view = plan.view;
      s.identity = identity_ + " #" + std::to_string(i);
      s.meta = sim_->meta(plan);
      index_of_[s.id] = i;
      out.push_back(std::move(s));
    }
    return out;
  }

  void process(ProcessContext& ctx) override {
    const auto it = index_of_.find(ctx.sample().id);
    if (it == index_of_.end()) throw internal_error("io.simulator: unknown sample '" + ctx.sample().id + "'");
    Frame f;
    sim_->render(it->second, f);
    ctx.out("frame", std::move(f));
  }

 private:
  std::shared_ptr<const Simulation> sim_;
  std::string identity_;
  std::unordered_map<std::string, std::size_t> index_of_;  // filled by enumerate, read-only after
};

class ObjectLibrarySource : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc(
        "The simulator's object library (52 objects, stable ids): one sample per object with its name, "
        "category, size and colours in the metadata, and a studio snapshot of it (for contact sheets "
        "and docs).");
    c.output<Frame>("frame", "a snapshot of the object alone on a plain floor, with ground truth");
    c.param_int("count", -1, "how many objects, in id order (-1 = all)").min(-1);
    c.param_float("angle", kPi / 6, "viewing angle of the snapshot, from the object's front").unit("rad");
    declare_sensor_params(c);
  }

  void configure(const Params& p) override {
    sensor_ = sensor_from_params(p);
    count_ = static_cast<int>(p.integer("count"));
    angle_ = p.number("angle");
  }

  std::vector<SampleInfo> enumerate() override {
    std::vector<SampleInfo> out;
    const auto& lib = object_library();
    const int n = count_ < 0 ? static_cast<int>(lib.size()) : std::min<int>(count_, static_cast<int>(lib.size()));
    for (int i = 0; i < n; ++i) {
      const ObjectModel& o = lib[static_cast<std::size_t>(i)];
      SampleInfo s;
      char id[16];
      std::snprintf(id, sizeof id, "object_%02d", o.id);
      s.id = id;
      s.identity = "io.object_library/1 #" + std::to_string(o.id);
      s.meta = {{"id", o.id},
                {"name", o.name},
                {"category", o.category},
                {"size", {o.extent[0], o.extent[1], o.extent[2]}},
                {"colours", o.colours},
                {"texture", o.texture},
                {"primitives", o.parts.size()}};
      out.push_back(std::move(s));
    }
    return out;
  }

  void process(ProcessContext& ctx) override {
    const int id = ctx.sample().meta.at("id").get<int>();
    const ObjectModel& o = library_object(id);
    SamplePlan plan;
    plan.room.size_x = plan.room.size_y = 12.0f;
    plan.room.floor = FloorKind::Tiles;
    plan.room.floor_colour = Vec3(0.75f, 0.75f, 0.73f);
    plan.room.wall_colour = Vec3(0.85f, 0.85f, 0.85f);
    plan.objects.push_back({id, 6.0f, 6.0f, 0.0f});
    plan.light.ambient = Vec3(0.45f, 0.45f, 0.45f);
    plan.light.lamp_position = Vec3(7.5f, 5.0f, 2.8f);
    plan.light.lamp_rgb = Vec3(1.6f, 1.6f, 1.55f);
    plan.light.lamp_falloff = 0.08f;
    const auto scene = build_scene(plan);
    // Frame the object: far enough for its largest side, aimed at its centre.
    const double size = std::max({o.extent[0], o.extent[1], o.extent[2]});
    const double d = std::max(1.2, 1.9 * size);
    const double cx = 6.0 + o.centre[0], cy = 6.0 + o.centre[1];
    CameraMount mount;
    mount.height = std::max(0.8, o.extent[2] * 0.9 + 0.3);
    mount.pitch = std::atan2(mount.height - o.centre[2], d);
    const double x = cx + d * std::cos(angle_), y = cy + d * std::sin(angle_);
    RenderRequest req;
    req.seed = hash2(7, static_cast<std::uint64_t>(id));
    Frame f;
    render_frame(*scene, camera_pose(x, y, angle_ + kPi, mount), sensor_, req, f);
    f.object_id = id;
    f.object_label = o.name;
    f.viewing_angle = angle_;
    f.distance = std::hypot(d, mount.height - o.centre[2]);
    ctx.out("frame", std::move(f));
  }

 private:
  SensorModel sensor_;
  int count_ = -1;
  double angle_ = 0.0;
};

}  // namespace

void register_simulator_sources(Registry& r) {
  r.node<SimulatorSource>("io.simulator");
  r.node<ObjectLibrarySource>("io.object_library");
}

}  // namespace homesight::io::sim
