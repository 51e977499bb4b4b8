#pragma once
// The live side of `homesight ros`: subscribes (roscpp) to the topics a ros.bag source names,
// pairs each colour image with the depth image nearest in stamp within sync_tolerance and the
// nearest CameraInfo, as ros.bag pairs them in a bag, keeps at most `queue` frames waiting for
// the pipeline and drops the oldest when a newer one arrives while it is full (a live robot wants
// the newest view). Poses come from a tf2_ros listener or odometry, as ros.bag gets them from
// the bag's /tf or odometry.
//
// Why not message_filters' ApproximateTime: it emits a set only once a later message has arrived
// on every topic, so the last frame of a recording (and every frame of a robot that stops) would
// wait forever. Here a colour image is paired as soon as a depth image and a CameraInfo at or
// after its stamp have arrived: messages come in stamp order, so no later one can be nearer.
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>

#include "algorithms/bag/bag_source.h"
#include "algorithms/bag/poses.h"
#include "homesight/node.h"
#include "homesight/registry.h"

namespace homesight::rosio {

struct LiveStats {
  std::size_t received = 0;  // synchronised frames that arrived
  std::size_t dropped = 0;   // of those, dropped because the pipeline was behind (or shutting down)
  std::size_t unpaired = 0;  // colour images without a depth image within sync_tolerance
  std::size_t taken = 0;     // handed to the pipeline
};

class LiveFeed {
 public:
  // Config errors name the parameter (no topics, pose: odometry without odom_topic, ...).
  LiveFeed(ros::NodeHandle& nh, BagSourceConfig config, std::size_t queue, double pose_timeout, std::string sequence);

  // Blocks until a frame is waiting and index is the next to hand out; fills the sample (id =
  // the stamp, sequence, view = index, meta: timestamp, frame_id) and returns true. False once
  // shutdown() was called.
  bool next(std::size_t index, SampleInfo& sample);
  // The Frame of sample `index` (taken once): converted by frame_from_messages, ros.bag's code,
  // with its pose from tf (waiting up to pose_timeout for the transform) or odometry.
  Frame take(std::size_t index);
  // When sample `index`'s first message was received (ros::Time::now() clock), for the latency.
  ros::Time receipt(std::size_t index);
  void shutdown();
  LiveStats stats();
  const BagSourceConfig& config() const { return config_; }
  std::string pose_mode() const { return pose_; }

  // The feed `homesight ros` runs: the ros.live source node reads from it (there is one per process).
  static LiveFeed* current;

 private:
  struct Pending {
    FrameMessages messages;
    sensor_msgs::CameraInfoConstPtr info;
    ros::Time receipt;
    std::string frame_id;
    std::uint32_t sec = 0, nsec = 0;
  };
  template <class M>
  struct Received {
    boost::shared_ptr<M const> msg;
    ros::Time receipt;
    double stamp() const { return msg->header.stamp.toSec(); }
  };
  void arrive(Pending p);  // under mutex_
  void pair_images();      // under mutex_
  void on_color(const ros::MessageEvent<sensor_msgs::Image const>& e);
  void on_depth(const ros::MessageEvent<sensor_msgs::Image const>& e);
  void on_info(const ros::MessageEvent<sensor_msgs::CameraInfo const>& e);
  void on_cloud(const ros::MessageEvent<sensor_msgs::PointCloud2 const>& cloud);
  void on_odometry(const nav_msgs::OdometryConstPtr& odom);
  bool pose_at(const Pending& p, Eigen::Isometry3d& pose, std::string& why);

  BagSourceConfig config_;
  std::size_t queue_;
  double pose_timeout_;
  std::string sequence_, pose_;
  ros::Subscriber color_sub_, depth_sub_, info_sub_, cloud_sub_, odom_sub_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Pending> waiting_;
  std::map<std::size_t, Pending> taken_;
  std::map<std::size_t, ros::Time> receipts_;
  std::size_t next_index_ = 0;
  bool shutdown_ = false;
  LiveStats stats_;
  std::deque<Received<sensor_msgs::Image>> colors_, depths_;  // not yet paired / recent
  std::deque<Received<sensor_msgs::CameraInfo>> infos_;       // recent
  sensor_msgs::CameraInfoConstPtr latest_info_;               // cloud mode
  std::vector<StampedPose> odom_;                             // sorted by stamp, the last few thousand
};

// The ros.live source node: ros.bag's parameters, frames from LiveFeed::current.
void register_live_source(Registry& r);

}  // namespace homesight::rosio
