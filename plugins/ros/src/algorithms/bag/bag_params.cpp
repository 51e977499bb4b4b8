#include "algorithms/bag/bag_params.h"

#include "homesight/error.h"

namespace homesight::rosio {

void declare_bag_params(Contract& c) {
  c.param_string("path", "", "the .bag file (ROS 1)");
  c.param_string("cloud_topic", "",
                 "a sensor_msgs/PointCloud2 topic (organized or not); or set color_topic + depth_topic");
  c.param_string("color_topic", "", "a sensor_msgs/Image colour topic (rgb8, bgr8, rgba8, bgra8, mono8)");
  c.param_string("depth_topic", "",
                 "a sensor_msgs/Image depth topic registered to the colour image (16UC1 in mm or 32FC1 in metres)");
  c.param_string("info_topic", "", "the sensor_msgs/CameraInfo topic giving the intrinsics (K); with clouds optional");
  c.param_float("depth_scale", 0.0, "depth units per metre; 0 = by encoding (16UC1: 1000, 32FC1: 1)")
      .unit("1/m")
      .min(0);
  c.param_float("min_depth", 0.0, "depths below this become NaN").unit("m").min(0);
  c.param_float("max_depth", 0.0, "depths above this become NaN; 0 = no limit").unit("m").min(0);
  c.param_float("sync_tolerance", 0.02,
                "largest stamp difference between a colour image and its depth image (TUM associate.py's default)")
      .unit("s")
      .min(0);
  c.param_enum(
      "pose", "auto", {"auto", "none", "tf", "odometry"},
      "where camera poses come from; auto: odometry when odom_topic is set, else tf when world_frame is set and "
      "the bag has /tf, else none");
  c.param_string("world_frame", "", "tf: the map / world frame id the poses are in");
  c.param_string("camera_frame", "", "tf: the camera's (optical) frame id; empty = the image's header.frame_id");
  c.param_string("odom_topic", "", "odometry: a nav_msgs/Odometry topic (the robot base in its world frame)");
  c.param_list(
      "mounting", Json::array({0, 0, 0, 0, 0, 0, 1}),
      "odometry: the camera's optical frame in the base frame, [tx, ty, tz, qx, qy, qz, qw] (metres, unit quaternion)");
  c.param_float("start", 0.0, "skip this long from the bag's first message").unit("s").min(0);
  c.param_float("duration", 0.0, "read this long from start; 0 = to the end").unit("s").min(0);
  c.param_int("frame_step", 1, "keep every frame_step-th frame").min(1);
  c.param_float("fx", 525.0, "clouds without info_topic: focal length in x (Kinect v1 default, thesis §3.2)")
      .unit("px")
      .min(1e-6);
  c.param_float("fy", 525.0, "clouds without info_topic: focal length in y (Kinect v1 default, thesis §3.2)")
      .unit("px")
      .min(1e-6);
  c.param_float("cx", 319.5, "clouds without info_topic: principal point x (Kinect v1 default, thesis §3.2)")
      .unit("px");
  c.param_float("cy", 239.5, "clouds without info_topic: principal point y (Kinect v1 default, thesis §3.2)")
      .unit("px");
}

BagSourceConfig bag_config(const Params& p) {
  BagSourceConfig c;
  c.path = p.string("path");
  c.cloud_topic = p.string("cloud_topic");
  c.color_topic = p.string("color_topic");
  c.depth_topic = p.string("depth_topic");
  c.info_topic = p.string("info_topic");
  c.depth.depth_scale = p.number("depth_scale");
  c.depth.min_depth = p.number("min_depth");
  c.depth.max_depth = p.number("max_depth");
  c.sync_tolerance = p.number("sync_tolerance");
  c.pose = p.string("pose");
  c.world_frame = p.string("world_frame");
  c.camera_frame = p.string("camera_frame");
  c.odom_topic = p.string("odom_topic");
  const std::vector<double> m = p.numbers("mounting");
  if (m.size() != 7)
    throw config_error("mounting needs 7 numbers [tx, ty, tz, qx, qy, qz, qw], got " + std::to_string(m.size()))
        .param("mounting");
  Eigen::Quaterniond q(m[6], m[3], m[4], m[5]);
  if (!(q.norm() > 1e-9)) throw config_error("mounting's quaternion is zero").param("mounting");
  c.mounting.setIdentity();
  c.mounting.translation() = Eigen::Vector3d(m[0], m[1], m[2]);
  c.mounting.linear() = q.normalized().toRotationMatrix();
  c.start = p.number("start");
  c.duration = p.number("duration");
  c.frame_step = int(p.integer("frame_step"));
  c.default_intrinsics.fx = p.number("fx"), c.default_intrinsics.fy = p.number("fy");
  c.default_intrinsics.cx = p.number("cx"), c.default_intrinsics.cy = p.number("cy");
  return c;
}

}  // namespace homesight::rosio
