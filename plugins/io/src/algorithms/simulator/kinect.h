#pragma once
// The simulated Kinect v1: ray casts the scene once per pixel and turns the exact geometry into
// what the sensor would have measured (noise, quantisation, holes) and what its colour camera
// would have seen (shading, exposure, noise, clipping, motion blur).
#include <Eigen/Geometry>
#include <cstdint>

#include "homesight/types/frame.h"
#include "scene.h"

namespace homesight::io::sim {

// Every parameter of the sensor; the defaults are the Kinect v1's (thesis §3.2, docs/simulator.md).
struct SensorModel {
  Intrinsics intrinsics;                    // 640x480, fx = fy = 525, cx = 319.5, cy = 239.5
  double min_depth = 0.8, max_depth = 4.0;  // metres; outside: NaN
  // Axial noise σz = c·z² (Khoshelham & Elberink 2012), applied in disparity space, where it is
  // constant: σd = c·f·b pixels. The Gaussian part is reduced so that, with the 1/8-pixel
  // quantisation on top, the total standard deviation is the model's.
  double noise_coefficient = 1.425e-3;  // 1/m
  double disparity_focal = 580.0;       // pixels (IR camera)
  double baseline = 0.075;              // metres (projector to IR camera)
  double subpixel = 0.125;              // disparity quantisation step, pixels
  bool quantise = true;
  // Dropout: the IR return s = ρ_IR · (0.35 + 0.65·cosθ) · min(1, range_ref / z), with ρ_IR the
  // mean of the albedo's mean and strongest channel unless the material says, is lost with
  // probability dark_dropout · (1 - s / dark_albedo)^1.5 below dark_albedo.
  double dark_albedo = 0.2;
  double dark_dropout = 0.85;
  double range_ref = 2.5;         // metres
  double specular_dropout = 0.6;  // × specularity × obliqueness
  double grazing_cos = 0.17;      // cos of incidence below which depth fades out (~80°)
  double edge_threshold = 0.04;   // a relative depth jump to a neighbour marks a discontinuity
  double edge_dropout = 0.4;      // probability of losing a discontinuity pixel
  bool projector_shadow = true;   // no depth where the projector's pattern is occluded
  double sunlight_dropout = 0.3;  // per unit of direct sun irradiance (IR wash-out)
  // Colour camera.
  double colour_noise = 2.0;  // 8-bit standard deviation
  bool auto_exposure = true;  // gain from the mean scene luminance: back-lit scenes go dark
  // Auto white balance: the share of the illuminant's colour cast the camera removes (0 = off).
  // The Kinect's colour camera balances white on chip, on by default in OpenNI/libfreenect.
  double white_balance = 0.8;
  double exposure_target = 0.2;     // mean linear luminance auto-exposure aims for
  double exposure = 1.0;            // gain when auto_exposure is off
  double exposure_time = 1.0 / 60;  // seconds, for motion blur
  bool motion_blur = true;
};

// Where the camera sits on the robot: by default 1.0 m above the floor, pitched down 15°, the
// thesis robot's mounting (docs/simulator.md).
struct CameraMount {
  double height = 1.0;                                   // metres
  double pitch = 15.0 * 3.14159265358979323846 / 180.0;  // radians, down
};

// Camera-to-map transform of the optical frame (x right, y down, z forward) for a robot at the
// planar pose (x, y, yaw) in the map (z up).
Eigen::Isometry3d camera_pose(double x, double y, double yaw, const CameraMount& mount = {});

struct RenderRequest {
  std::uint64_t seed = 0;  // per-sample seed: every random number of the frame derives from it
  double yaw_rate = 0.0;   // rad/s, for motion blur
  double timestamp = 0.0;  // seconds
};

// Render one frame. Fills cloud (organized, NaN where invalid), intrinsics, camera_pose,
// has_pose, timestamp, instance_labels and class_labels; leaves the sample ground truth
// (object id, angle, distance) to the caller. Thread-safe; uses thread-local scratch buffers.
void render_frame(const Scene& scene, const Eigen::Isometry3d& camera_to_map, const SensorModel& sensor,
                  const RenderRequest& request, Frame& out);

// Per-pixel ray cast only (no sensor model): true z (inf on a miss) and the primitive hit
// (-1 on a miss), for tests and ground-truth checks.
void cast_depth(const Scene& scene, const Eigen::Isometry3d& camera_to_map, const Intrinsics& intrinsics,
                std::vector<float>& z, std::vector<int>& prim);

}  // namespace homesight::io::sim
