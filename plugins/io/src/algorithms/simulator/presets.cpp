#include "presets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "homesight/error.h"
#include "object_library.h"
#include "rng.h"

namespace homesight::io::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kAngles = 6;  // 0°, 60°, ..., 300° (thesis §3.3)
constexpr std::uint8_t kObjectClass = static_cast<std::uint8_t>(PixelClass::Object);

std::string format_id(const char* fmt, int a, int b = 0, int c = 0) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

double wrap_angle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

Footprint footprint_of(const ObjectModel& m, double x, double y, double yaw) {
  const float c = static_cast<float>(std::cos(yaw)), s = static_cast<float>(std::sin(yaw));
  const float cx = static_cast<float>(x) + c * m.centre[0] - s * m.centre[1];
  const float cy = static_cast<float>(y) + s * m.centre[0] + c * m.centre[1];
  return {cx, cy, static_cast<float>(yaw), 0.5f * m.extent[0], 0.5f * m.extent[1]};
}

// Offline distances: K distances evenly spaced over 1-4 m, visited out and back (the robot moving
// back and forth, docs/simulator.md): out through every other one, back through the ones in between.
double offline_distance(int v, int views) {
  if (views <= 1) return 2.5;
  const int out = (views + 1) / 2;
  const int j = v < out ? 2 * v : 2 * (views - 1 - v) + 1;
  return 1.0 + 3.0 * j / (views - 1);
}

Lighting office_light(float x, float y, float jitter) {
  Lighting L;
  L.ambient = Vec3(0.33f, 0.33f, 0.33f) * jitter;
  L.lamp_position = Vec3(x + 0.8f, y - 0.6f, 2.6f);
  L.lamp_rgb = Vec3(1.5f, 1.45f, 1.35f) * jitter;
  L.lamp_falloff = 0.08f;
  return L;
}

// Sunlight entering through a window of `wall`: elevation and azimuth in radians.
void add_sun(Lighting& L, const RoomSpec& room, int wall, double elevation, double azimuth, const Vec3& rgb) {
  const WallFrame f = room.wall(wall);
  const Vec3 horiz =
      (f.inward * static_cast<float>(std::cos(azimuth)) + f.along * static_cast<float>(std::sin(azimuth)));
  L.sun = true;
  L.sun_direction =
      (horiz * static_cast<float>(std::cos(elevation)) - Vec3::UnitZ() * static_cast<float>(std::sin(elevation)))
          .normalized();
  L.sun_rgb = rgb;
}

// Random lighting for a segmentation scene: neutral, sunny, dim or cool daylight.
Lighting random_light(Rng& rng, const RoomSpec& room) {
  Lighting L = office_light(0.5f * room.size_x, 0.5f * room.size_y, static_cast<float>(rng.uniform(0.85, 1.15)));
  L.lamp_position = Vec3(0.5f * room.size_x, 0.5f * room.size_y, room.wall_height - 0.1f);
  const int kind = rng.integer(0, 3);
  if (kind == 1 && !room.windows.empty()) {
    L.ambient = Vec3(0.22f, 0.2f, 0.17f);
    add_sun(L, room, room.windows[0].wall, rng.uniform(0.4, 0.7), rng.uniform(-0.5, 0.5), Vec3(3.0f, 2.4f, 1.6f));
  } else if (kind == 2) {
    L.ambient = Vec3(0.12f, 0.12f, 0.13f);
    L.lamp_rgb = Vec3(0.7f, 0.62f, 0.5f);
    L.lamp_falloff = 0.3f;
    L.exposure_bias = 0.7f;
  } else if (kind == 3) {
    L.ambient = Vec3(0.38f, 0.4f, 0.46f);
    L.lamp_rgb = Vec3(0.6f, 0.62f, 0.7f);
  }
  return L;
}

}  // namespace

PresetDefaults preset_defaults(const std::string& preset, const std::string& scale) {
  const bool full = scale == "full";
  if (preset == "offline") return full ? PresetDefaults{52, 70, 0} : PresetDefaults{12, 5, 0};
  if (preset == "online") return full ? PresetDefaults{23, 0, 150} : PresetDefaults{8, 0, 40};
  return full ? PresetDefaults{8, 0, 70} : PresetDefaults{8, 0, 10};
}

SimConfig resolve(SimConfig c) {
  if (c.preset != "offline" && c.preset != "online" && c.preset != "segmentation")
    throw config_error("unknown simulator preset '" + c.preset + "'" +
                       did_you_mean(c.preset, {"offline", "online", "segmentation"}))
        .param("preset");
  if (c.scale != "small" && c.scale != "full")
    throw config_error("unknown scale '" + c.scale + "' (small or full)").param("scale");
  const PresetDefaults d = preset_defaults(c.preset, c.scale);
  if (c.objects < 0) c.objects = d.objects;
  if (c.per_angle < 0) c.per_angle = d.per_angle;
  if (c.frames < 0) c.frames = d.frames;
  const int library = static_cast<int>(object_library().size());
  if (c.objects < 1 || c.objects > library)
    throw config_error("objects must be between 1 and " + std::to_string(library) + ", got " +
                       std::to_string(c.objects))
        .param("objects");
  if (c.preset == "offline" && c.per_angle < 1) throw config_error("per_angle must be at least 1").param("per_angle");
  if (c.preset != "offline" && c.frames < 1) throw config_error("frames must be at least 1").param("frames");
  return c;
}

std::shared_ptr<Scene> build_scene(const SamplePlan& plan) {
  auto scene = std::make_shared<Scene>();
  build_room(plan.room, *scene);
  for (const PlacedObject& o : plan.objects) {
    const ObjectModel& m = library_object(o.id);
    scene->add_parts(m.parts, m.materials, o.x, o.y, o.yaw, static_cast<std::uint16_t>(o.id + 1), kObjectClass);
  }
  scene->light = plan.light;
  scene->finalize();
  return scene;
}

Simulation::Simulation(const SimConfig& config) : config_(resolve(config)) {
  if (config_.preset == "offline") {
    objects_ = select_objects(config_.objects);
    size_ = objects_.size() * kAngles * static_cast<std::size_t>(config_.per_angle);
    return;
  }
  size_ = static_cast<std::size_t>(config_.frames);
  if (config_.preset == "segmentation") return;

  // ---- online: one room with the objects, one tour through it.
  objects_ = select_objects(config_.objects);
  Rng rng(hash2(config_.seed, hash_string("online-room")));
  const bool full = config_.scale == "full";
  const float sx = full ? 8.0f : 6.5f, sy = full ? 7.0f : 5.5f, lane = full ? 1.6f : 1.5f;
  SamplePlan& room = online_room_;
  room.room = random_room(rng, sx, sy, 4, full ? 2 : 1, true);
  room.room.cords.clear();
  // Keep fixtures away from the corners the robot turns in; cords along walls, off the lane.
  for (int k = 0; k < 2; ++k) {
    const int w = rng.integer(0, 3);
    const WallFrame f = room.room.wall(w);
    const float along = static_cast<float>(rng.uniform(lane + 0.3, f.length - lane - 0.3));
    const Vec3 a = f.origin + f.along * along + f.inward * 0.03f;
    room.room.cords.push_back(
        {a, a + f.along * static_cast<float>(rng.uniform(0.6, 1.2)) + f.inward * 0.4f, Vec3(0.05f, 0.05f, 0.05f)});
  }
  // Lighting unlike the offline set: warm sunlight through a window, back-light, dim corners.
  Lighting& L = room.light;
  L.ambient = Vec3(0.2f, 0.19f, 0.16f);
  L.lamp_position = Vec3(0.5f * sx, 0.5f * sy, 2.5f);
  L.lamp_rgb = Vec3(0.95f, 0.8f, 0.6f);
  L.lamp_falloff = 0.3f;
  if (!room.room.windows.empty())
    add_sun(L, room.room, room.room.windows[0].wall, rng.uniform(0.35, 0.6), rng.uniform(-0.5, 0.5),
            Vec3(3.2f, 2.5f, 1.6f));
  room.room.sky = Vec3(4.0f, 3.8f, 3.4f);

  // The tour: a counter-clockwise loop `lane` metres from the walls, straight runs at 0.3 m/s,
  // stops, looks to the side and fast turns at the corners (like a remote-controlled robot).
  const double x0 = lane, y0 = lane, x1 = sx - lane, y1 = sy - lane;
  const double corners[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  const double needed = config_.frames * config_.frame_interval + 1.0;
  int k = rng.integer(0, 3);
  double t = 0, x = corners[k][0], y = corners[k][1], yaw = k * kPi / 2;
  auto drive = [&](double dist) {
    const double v = 0.3;
    tour_.push_back({t, dist / v, x, y, yaw, v, 0});
    t += dist / v, x += dist * std::cos(yaw), y += dist * std::sin(yaw);
  };
  auto turn = [&](double angle, double rate) {
    tour_.push_back({t, std::abs(angle) / rate, x, y, yaw, 0, angle > 0 ? rate : -rate});
    t += std::abs(angle) / rate, yaw = wrap_angle(yaw + angle);
  };
  auto stop = [&](double duration) {
    tour_.push_back({t, duration, x, y, yaw, 0, 0});
    t += duration;
  };
  while (t < needed) {
    const int next = (k + 1) & 3;
    const double len = std::hypot(corners[next][0] - corners[k][0], corners[next][1] - corners[k][1]);
    double done = 0;
    const int events = rng.integer(0, 2);
    for (int e = 0; e < events; ++e) {
      const double at = len * (e + rng.uniform(0.3, 0.8)) / events;
      if (at <= done) continue;
      drive(at - done);
      done = at;
      if (rng.chance(0.4)) {
        stop(rng.uniform(1.0, 2.0));
      } else {
        const double look = (rng.chance(0.75) ? 1 : -1) * rng.uniform(0.7, 1.2);  // + = into the room
        turn(look, 2.2);
        stop(rng.uniform(0.5, 1.0));
        turn(-look, 2.2);
      }
    }
    drive(len - done);
    stop(0.5);
    turn(kPi / 2, 2.6);  // a fast turn at the corner
    k = next;
  }

  // Objects: near the walls (facing the room) and inside the loop, never touching each other,
  // the fixtures or the robot's lane.
  std::vector<Footprint> taken = fixture_footprints(room.room);
  std::vector<int> order = objects_;
  std::stable_sort(order.begin(), order.end(), [](int a, int b) {
    const auto &ma = library_object(a), &mb = library_object(b);
    return ma.extent[0] * ma.extent[1] > mb.extent[0] * mb.extent[1];
  });
  auto lane_clear = [&](const Footprint& f) {
    for (int c = 0; c < 4; ++c) {
      const double* a = corners[c];
      const double* b = corners[(c + 1) & 3];
      const int steps = static_cast<int>(std::hypot(b[0] - a[0], b[1] - a[1]) / 0.1);
      for (int s = 0; s <= steps; ++s) {
        const double u = static_cast<double>(s) / steps;
        if (distance_to(f, static_cast<float>(a[0] + u * (b[0] - a[0])), static_cast<float>(a[1] + u * (b[1] - a[1]))) <
            0.55f)
          return false;
      }
    }
    return true;
  };
  for (int id : order) {
    const ObjectModel& m = library_object(id);
    bool placed = false;
    for (int tries = 0; tries < 3000 && !placed; ++tries) {
      double px, py, pyaw;
      if ((tries / 300) % 2 == 0) {  // against a wall, facing the room
        const int w = rng.integer(0, 3);
        const WallFrame f = room.room.wall(w);
        const double depth = 0.5 * m.extent[0] + rng.uniform(0.05, 0.35);
        const double along = rng.uniform(0.3, f.length - 0.3);
        px = f.origin[0] + f.along[0] * along + f.inward[0] * depth;
        py = f.origin[1] + f.along[1] * along + f.inward[1] * depth;
        pyaw = std::atan2(f.inward[1], f.inward[0]) + rng.uniform(-0.4, 0.4);
      } else {  // inside the loop
        px = rng.uniform(x0 + 0.5, x1 - 0.5);
        py = rng.uniform(y0 + 0.5, y1 - 0.5);
        pyaw = rng.uniform(-kPi, kPi);
      }
      const Footprint fp = footprint_of(m, px, py, pyaw);
      const float cs = std::abs(std::cos(fp.yaw)), sn = std::abs(std::sin(fp.yaw));
      const float ex = fp.hx * cs + fp.hy * sn, ey = fp.hx * sn + fp.hy * cs;
      if (fp.x - ex < 0.03f || fp.y - ey < 0.03f || fp.x + ex > sx - 0.03f || fp.y + ey > sy - 0.03f) continue;
      if (!lane_clear(fp)) continue;
      bool clash = false;
      for (const Footprint& o : taken) clash |= overlaps(fp, o, 0.08f);
      if (clash) continue;
      taken.push_back(fp);
      room.objects.push_back({id, static_cast<float>(px), static_cast<float>(py), static_cast<float>(pyaw)});
      placed = true;
    }
    if (!placed)
      throw config_error("online preset: no room left for '" + m.name + "' (" + std::to_string(config_.objects) +
                         " objects in a " + std::to_string(static_cast<int>(sx)) + " m room); use fewer objects")
          .param("objects");
  }
  // Objects listed in id order, whatever order they were placed in.
  std::sort(room.objects.begin(), room.objects.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  online_scene_ = build_scene(room);
}

SamplePlan Simulation::plan(std::size_t index) const {
  if (index >= size_) throw internal_error("simulator sample index " + std::to_string(index) + " out of range");
  if (config_.preset == "offline") return plan_offline(index);
  if (config_.preset == "online") return plan_online(index);
  return plan_segmentation(index);
}

SamplePlan Simulation::plan_offline(std::size_t index) const {
  const int K = config_.per_angle;
  const int o = static_cast<int>(index / (kAngles * K)), a = static_cast<int>((index / K) % kAngles),
            v = static_cast<int>(index % K);
  SamplePlan p;
  p.object_id = objects_[static_cast<std::size_t>(o)];
  p.angle_index = a;
  p.id = format_id("o%02d_a%d_v%03d", p.object_id, a, v);
  p.render_seed = hash3(view_seed(), hash_string("offline"), index);
  Rng rng(p.render_seed);
  // A clear area: a big room whose walls are beyond the sensor's range, one floor per dataset.
  Rng room_rng(hash2(config_.seed, hash_string("offline-room")));
  p.room = random_room(room_rng, 14.0f, 14.0f, 4, 0, false);
  const ObjectModel& m = library_object(p.object_id);
  Rng obj_rng(hash3(config_.seed, hash_string("offline-object"), static_cast<std::uint64_t>(p.object_id)));
  const double psi = obj_rng.uniform(-kPi, kPi);
  const float ox = 7.0f, oy = 7.0f;
  p.objects.push_back({p.object_id, ox, oy, static_cast<float>(psi)});
  // The object's bounding-box centre, which the robot faces and distances refer to.
  const double cx = ox + std::cos(psi) * m.centre[0] - std::sin(psi) * m.centre[1];
  const double cy = oy + std::sin(psi) * m.centre[0] + std::cos(psi) * m.centre[1];
  p.viewing_angle = a * (2 * kPi / kAngles) + rng.gauss() * (1.5 * kPi / 180);
  p.ground_distance = std::clamp(offline_distance(v, K) + 0.02 * rng.gauss(), 0.95, 4.05);
  const double beta = psi + p.viewing_angle;
  p.robot_x = cx + p.ground_distance * std::cos(beta);
  p.robot_y = cy + p.ground_distance * std::sin(beta);
  p.robot_yaw = wrap_angle(beta + kPi + 0.03 * rng.gauss());
  const double dz = config_.mount.height - m.centre[2];
  p.distance = std::sqrt(p.ground_distance * p.ground_distance + dz * dz);
  p.light = office_light(ox, oy, static_cast<float>(1.0 + 0.05 * rng.gauss()));
  return p;
}

SamplePlan Simulation::plan_online(std::size_t index) const {
  SamplePlan p = online_room_;
  p.id = format_id("f%04d", static_cast<int>(index));
  p.sequence = "online_s" + std::to_string(config_.seed);
  p.view = static_cast<int>(index);
  p.render_seed = hash3(view_seed(), hash_string("online"), index);
  p.timestamp = (static_cast<double>(index) + 0.5) * config_.frame_interval;
  const Motion* seg = &tour_.back();
  for (const Motion& mo : tour_)
    if (p.timestamp < mo.t0 + mo.duration) {
      seg = &mo;
      break;
    }
  const double tau = std::min(seg->duration, p.timestamp - seg->t0);
  p.robot_x = seg->x0 + seg->v * tau * std::cos(seg->yaw0);
  p.robot_y = seg->y0 + seg->v * tau * std::sin(seg->yaw0);
  p.robot_yaw = wrap_angle(seg->yaw0 + seg->w * tau);
  p.yaw_rate = seg->w;
  return p;
}

SamplePlan Simulation::plan_segmentation(std::size_t index) const {
  SamplePlan p;
  p.id = format_id("s%03d", static_cast<int>(index));
  p.render_seed = hash3(config_.seed, hash_string("segmentation"), index);
  Rng rng(hash2(p.render_seed, hash_string("scene")));
  const float sx = static_cast<float>(rng.uniform(4.5, 8.0)), sy = static_cast<float>(rng.uniform(4.0, 7.0));
  p.room = random_room(rng, sx, sy, rng.integer(2, 4), 2, true);
  p.light = random_light(rng, p.room);
  // The camera faces one of the walls from 2-4 m.
  std::vector<int> present;
  for (int w = 0; w < 4; ++w)
    if (p.room.walls[w]) present.push_back(w);
  const WallFrame f =
      p.room.wall(present[static_cast<std::size_t>(rng.integer(0, static_cast<int>(present.size()) - 1))]);
  const double depth_room = (std::abs(f.inward[0]) > 0.5f) ? sx : sy;
  const double back = rng.uniform(2.2, std::max(2.3, std::min(4.0, depth_room - 0.6)));
  const double along = rng.uniform(0.3, 0.7) * f.length;
  p.robot_x = f.origin[0] + f.along[0] * along + f.inward[0] * back;
  p.robot_y = f.origin[1] + f.along[1] * along + f.inward[1] * back;
  p.robot_yaw = wrap_angle(std::atan2(-f.inward[1], -f.inward[0]) + rng.uniform(-0.6, 0.6));
  // Objects: mostly in front of the camera, anywhere else in the room otherwise.
  std::vector<int> ids(object_library().size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  for (std::size_t i = ids.size() - 1; i > 0; --i)
    std::swap(ids[i], ids[static_cast<std::size_t>(rng.integer(0, static_cast<int>(i)))]);
  const int count = rng.integer(std::min(3, config_.objects), config_.objects);
  std::vector<Footprint> taken = fixture_footprints(p.room);
  for (int n = 0; n < count; ++n) {
    const ObjectModel& m = library_object(ids[static_cast<std::size_t>(n)]);
    for (int tries = 0; tries < 300; ++tries) {
      double px, py;
      if (rng.chance(0.75)) {
        const double r = rng.uniform(1.4, 3.8), bearing = p.robot_yaw + rng.uniform(-0.45, 0.45);
        px = p.robot_x + r * std::cos(bearing);
        py = p.robot_y + r * std::sin(bearing);
      } else {
        px = rng.uniform(0.3, sx - 0.3);
        py = rng.uniform(0.3, sy - 0.3);
      }
      const double pyaw = rng.uniform(-kPi, kPi);
      const Footprint fp = footprint_of(m, px, py, pyaw);
      const float cs = std::abs(std::cos(fp.yaw)), sn = std::abs(std::sin(fp.yaw));
      const float ex = fp.hx * cs + fp.hy * sn, ey = fp.hx * sn + fp.hy * cs;
      if ((p.room.walls[3] && fp.x - ex < 0.03f) || (p.room.walls[0] && fp.y - ey < 0.03f) ||
          (p.room.walls[1] && fp.x + ex > sx - 0.03f) || (p.room.walls[2] && fp.y + ey > sy - 0.03f))
        continue;
      if (distance_to(fp, static_cast<float>(p.robot_x), static_cast<float>(p.robot_y)) < 0.9f) continue;
      bool clash = false;
      for (const Footprint& o : taken) clash |= overlaps(fp, o, 0.03f);
      if (clash) continue;
      taken.push_back(fp);
      p.objects.push_back({m.id, static_cast<float>(px), static_cast<float>(py), static_cast<float>(pyaw)});
      break;
    }
  }
  return p;
}

std::shared_ptr<const Scene> Simulation::scene(const SamplePlan& plan) const {
  if (config_.preset == "online") return online_scene_;
  return build_scene(plan);
}

Eigen::Isometry3d Simulation::camera(const SamplePlan& plan) const {
  return camera_pose(plan.robot_x, plan.robot_y, plan.robot_yaw, config_.mount);
}

Json Simulation::meta(const SamplePlan& p) const {
  auto pose = [](double x, double y, double yaw) { return Json{{"x", x}, {"y", y}, {"yaw", yaw}}; };
  Json m = Json::object();
  m["preset"] = config_.preset;
  m["seed"] = config_.seed;
  m["scale"] = config_.scale;
  if (p.object_id >= 0) {
    const ObjectModel& o = library_object(p.object_id);
    m["object_id"] = p.object_id;
    m["object_name"] = o.name;
    m["angle_index"] = p.angle_index;
    m["viewing_angle"] = p.viewing_angle;
    m["distance"] = p.distance;
    m["ground_distance"] = p.ground_distance;
    m["object_pose"] = pose(p.objects[0].x, p.objects[0].y, p.objects[0].yaw);
  }
  m["robot_pose"] = pose(p.robot_x, p.robot_y, p.robot_yaw);
  if (config_.preset == "online") {
    m["timestamp"] = p.timestamp;
    m["yaw_rate"] = p.yaw_rate;
  }
  if (p.object_id < 0) {
    Json objs = Json::array();
    for (const auto& o : p.objects)
      objs.push_back({{"id", o.id}, {"name", library_object(o.id).name}, {"pose", pose(o.x, o.y, o.yaw)}});
    m["objects"] = objs;
  }
  int windows = static_cast<int>(p.room.windows.size()), walls = 0;
  for (bool w : p.room.walls) walls += w;
  m["room"] = {{"size", {p.room.size_x, p.room.size_y}},
               {"floor", to_string(p.room.floor)},
               {"walls", walls},
               {"windows", windows},
               {"sun", p.light.sun}};
  return m;
}

void Simulation::render(std::size_t index, Frame& out) const {
  const SamplePlan p = plan(index);
  const auto sc = scene(p);
  RenderRequest req;
  req.seed = p.render_seed;
  req.yaw_rate = p.yaw_rate;
  req.timestamp = p.timestamp;
  render_frame(*sc, camera(p), config_.sensor, req, out);
  if (p.object_id >= 0) {
    out.object_id = p.object_id;
    out.object_label = library_object(p.object_id).name;
    out.viewing_angle = p.viewing_angle;
    out.distance = p.distance;
  }
}

}  // namespace homesight::io::sim
