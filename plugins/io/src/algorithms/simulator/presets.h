#pragma once
// The three datasets of the thesis, simulated (docs/simulator.md): `offline` (each object alone, 6 viewing
// angles, 1-4 m), `online` (a robot touring a room with 23 of the objects) and `segmentation`
// (rooms with floor / wall / object / other per pixel). Every sample is a pure function of
// (seed, preset, parameters, sample index).
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/types/frame.h"
#include "kinect.h"
#include "room.h"
#include "scene.h"

namespace homesight::io::sim {

struct SimConfig {
  std::string preset = "offline";  // offline | online | segmentation
  std::uint64_t seed = 1;
  // Offline and online: the seed of per-view randomness (noise, pose and lamp jitter); -1 = seed.
  long long view_seed = -1;
  std::string scale = "small";  // small | full
  int objects = -1;             // offline: objects; online: objects in the room; segmentation: max per scene
  int per_angle = -1;           // offline: views per viewing angle
  int frames = -1;              // online: frames; segmentation: scenes
  double frame_interval = 0.5;  // online: seconds between frames
  SensorModel sensor;
  CameraMount mount;
};

// Resolve -1 counts to the scale's defaults and check the configuration (throws Error(Config)).
SimConfig resolve(SimConfig config);

struct PlacedObject {
  int id;
  float x, y, yaw;  // pose of the object frame on the floor
};

// Everything about one sample except the built scene.
struct SamplePlan {
  std::string id, sequence;
  int view = -1;
  RoomSpec room;
  std::vector<PlacedObject> objects;
  Lighting light;
  double robot_x = 0, robot_y = 0, robot_yaw = 0, yaw_rate = 0, timestamp = 0;
  std::uint64_t render_seed = 0;
  // Offline ground truth.
  int object_id = -1, angle_index = -1;
  double viewing_angle = 0, distance = 0, ground_distance = 0;
};

class Simulation {
 public:
  explicit Simulation(const SimConfig& config);  // resolves the config; builds the online room once
  const SimConfig& config() const { return config_; }
  std::size_t size() const { return size_; }
  SamplePlan plan(std::size_t index) const;
  // Sample metadata for SampleInfo::meta (no rendering).
  Json meta(const SamplePlan& plan) const;
  // The scene of a sample (shared by every frame of the online run).
  std::shared_ptr<const Scene> scene(const SamplePlan& plan) const;
  Eigen::Isometry3d camera(const SamplePlan& plan) const;
  // Render a sample and fill its ground truth.
  void render(std::size_t index, Frame& out) const;

 private:
  std::uint64_t view_seed() const {
    return config_.view_seed < 0 ? config_.seed : static_cast<std::uint64_t>(config_.view_seed);
  }
  SamplePlan plan_offline(std::size_t index) const;
  SamplePlan plan_online(std::size_t index) const;
  SamplePlan plan_segmentation(std::size_t index) const;

  SimConfig config_;
  std::size_t size_ = 0;
  std::vector<int> objects_;  // offline / online object ids
  // Online: one room, one tour.
  SamplePlan online_room_;
  std::shared_ptr<const Scene> online_scene_;
  struct Motion {
    double t0, duration, x0, y0, yaw0, v, w;  // straight at v along yaw0, or turn at rate w
  };
  std::vector<Motion> tour_;
};

// Build the scene of a plan: room, objects (instance = id + 1, class object), lighting.
std::shared_ptr<Scene> build_scene(const SamplePlan& plan);

// The scale's default counts, for documentation and help texts.
struct PresetDefaults {
  int objects, per_angle, frames;
};
PresetDefaults preset_defaults(const std::string& preset, const std::string& scale);

}  // namespace homesight::io::sim
