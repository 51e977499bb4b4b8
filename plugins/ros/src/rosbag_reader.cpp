// io.rosbag: a ROS 1 bag as a sequence of Frames — a PointCloud2 topic, or colour + depth Image
// topics with their CameraInfo — with camera poses from /tf or from odometry and a fixed mounting.
#include <filesystem>
#include <memory>

#include "bag/bag_source.h"
#include "formats/files.h"
#include "homesight/error.h"
#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "sample_table.h"

namespace homesight::rosio {

// The contract io.rosbag and `homesight ros` share (the live node subscribes to the same topics).
void declare_bag_params(Contract& c) {
  c.param_string("path", "", "the .bag file (ROS 1)");
  c.param_string("cloud_topic", "", "a sensor_msgs/PointCloud2 topic (organized or not); or set color_topic + depth_topic");
  c.param_string("color_topic", "", "a sensor_msgs/Image colour topic (rgb8, bgr8, rgba8, bgra8, mono8)");
  c.param_string("depth_topic", "",
                 "a sensor_msgs/Image depth topic registered to the colour image (16UC1 in mm or 32FC1 in metres)");
  c.param_string("info_topic", "", "the sensor_msgs/CameraInfo topic giving the intrinsics (K); with clouds optional");
  c.param_float("depth_scale", 0.0, "depth units per metre; 0 = by encoding (16UC1: 1000, 32FC1: 1)").unit("1/m").min(0);
  c.param_float("min_depth", 0.0, "depths below this become NaN").unit("m").min(0);
  c.param_float("max_depth", 0.0, "depths above this become NaN; 0 = no limit").unit("m").min(0);
  c.param_float("sync_tolerance", 0.02,
                "largest stamp difference between a colour image and its depth image (TUM associate.py's default)")
      .unit("s")
      .min(0);
  c.param_enum("pose", "auto", {"auto", "none", "tf", "odometry"},
               "where camera poses come from; auto: odometry when odom_topic is set, else tf when world_frame is set and "
               "the bag has /tf, else none");
  c.param_string("world_frame", "", "tf: the map / world frame id the poses are in");
  c.param_string("camera_frame", "", "tf: the camera's (optical) frame id; empty = the image's header.frame_id");
  c.param_string("odom_topic", "", "odometry: a nav_msgs/Odometry topic (the robot base in its world frame)");
  c.param_list("mounting", Json::array({0, 0, 0, 0, 0, 0, 1}),
               "odometry: the camera's optical frame in the base frame, [tx, ty, tz, qx, qy, qz, qw] (metres, unit quaternion)");
  c.param_float("start", 0.0, "skip this long from the bag's first message").unit("s").min(0);
  c.param_float("duration", 0.0, "read this long from start; 0 = to the end").unit("s").min(0);
  c.param_int("frame_step", 1, "keep every frame_step-th frame").min(1);
  c.param_float("fx", 525.0, "clouds without info_topic: focal length in x (Kinect v1 default, thesis §3.2)").unit("px").min(1e-6);
  c.param_float("fy", 525.0, "clouds without info_topic: focal length in y (Kinect v1 default, thesis §3.2)").unit("px").min(1e-6);
  c.param_float("cx", 319.5, "clouds without info_topic: principal point x (Kinect v1 default, thesis §3.2)").unit("px");
  c.param_float("cy", 239.5, "clouds without info_topic: principal point y (Kinect v1 default, thesis §3.2)").unit("px");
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
  if (m.size() != 7) throw config_error("mounting needs 7 numbers [tx, ty, tz, qx, qy, qz, qw], got " + std::to_string(m.size())).param("mounting");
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

namespace {

class RosbagReader : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc("Reads a ROS 1 bag as organized Frames: colour + depth sensor_msgs/Image topics with their CameraInfo "
          "(synchronised by header stamp within sync_tolerance), or a sensor_msgs/PointCloud2 topic. Camera poses from "
          "/tf (world_frame, camera_frame; interpolated at the stamp) or from nav_msgs/Odometry and a fixed mounting. "
          "Sample id = the header stamp (sec.nsec). `homesight bag BAG` lists a bag's topics.");
    c.output<Frame>("frame", "organized XYZRGBA cloud, intrinsics from CameraInfo, camera-to-world pose when known, timestamp");
    declare_bag_params(c);
  }

  void configure(const Params& p) override { config_ = bag_config(p); }

  std::vector<SampleInfo> enumerate() override {
    auto source = std::make_shared<BagSource>(config_);
    std::vector<BagSample> samples = source->enumerate();
    const std::string identity = io::files::identity(config_.path);
    const std::string sequence = std::filesystem::path(config_.path).stem().string();
    const bool cloud = !config_.cloud_topic.empty();
    std::vector<SampleInfo> infos;
    std::vector<Item> items;
    for (const auto& s : samples) {
      SampleInfo i;
      i.id = s.id;
      i.sequence = sequence;
      i.view = s.view;
      i.identity = identity + ";" + (cloud ? config_.cloud_topic : config_.color_topic + "+" + config_.depth_topic) + "@" + s.id;
      i.meta["timestamp"] = s.stamp;
      i.meta["bag"] = config_.path;
      infos.push_back(std::move(i));
      items.push_back({source, s});
    }
    table_.set(infos, std::move(items));
    return infos;
  }

  void process(ProcessContext& ctx) override {
    const Item item = table_.find(ctx.sample(), [this] { enumerate(); });
    try {
      ctx.out<Frame>("frame", item.source->read(item.sample));
    } catch (Error& e) {
      throw e.sample(ctx.sample().id).node(ctx.node());
    }
  }

 private:
  struct Item {
    std::shared_ptr<BagSource> source;  // shared: the open bag and the CameraInfos
    BagSample sample;
  };
  BagSourceConfig config_;
  io::SampleTable<Item> table_;
};

}  // namespace

void register_rosbag_reader(Registry& r) { r.node<RosbagReader>("io.rosbag"); }

}  // namespace homesight::rosio
