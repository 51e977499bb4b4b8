#pragma once
// A camera frame: the organized RGB-D cloud, its intrinsics, where the camera stood, and any
// ground truth the source knows (the simulator knows everything, real scans usually nothing).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/value.h"

namespace homesight {

struct Intrinsics {
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;  // Kinect v1 defaults (thesis §3.2)
  int width = 640, height = 480;
};

// Per-pixel ground-truth classes of the segmentation set (thesis §4.4). None = no valid depth;
// Other = clutter that is neither floor, wall nor an object (cupboards, doors, cords).
enum class PixelClass : std::uint8_t { None = 0, Floor = 1, Wall = 2, Object = 3, Other = 4 };

struct Frame {
  using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;
  Cloud::ConstPtr cloud;  // organized (width x height) when the source is a depth image
  Intrinsics intrinsics;
  // Camera-to-map transform; the camera frame is x right, y down, z forward (optical frame).
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();
  bool has_pose = false;
  double timestamp = 0.0;  // seconds

  // Ground truth, when the source knows it (-1 / NaN / empty otherwise).
  std::string object_label;  // the object a training view shows
  int object_id = -1;
  double viewing_angle = std::numeric_limits<double>::quiet_NaN();  // radians
  double distance = std::numeric_limits<double>::quiet_NaN();       // metres, camera to object
  std::vector<std::uint16_t> instance_labels;                       // per pixel: 0 = background, k = object id + 1
  std::vector<std::uint8_t> class_labels;                           // per pixel: PixelClass

  bool organized() const { return cloud && cloud->height > 1; }
};
HOMESIGHT_TYPE_NAME(Frame, "Frame");

Json to_json(const Frame& f);  // summary: size, intrinsics, pose, ground truth (no points)

}  // namespace homesight
