#pragma once
// Reading a ROS 1 bag as a sequence of posed Frames (ros.bag). The ROS libraries
// (rosbag_storage, the message packages, tf2) do all (de)serialisation and the tf interpolation.
#include <Eigen/Geometry>
#include <boost/shared_ptr.hpp>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "algorithms/bag/convert.h"
#include "homesight/types/frame.h"

namespace rosbag {
class Bag;
}

namespace homesight::rosio {

// What is in a bag: per topic its type, message count and first / last receipt time.
struct TopicInfo {
  std::string name, type;
  std::size_t messages = 0;
  double first = 0, last = 0;  // bag (receipt) time, seconds
  double rate() const { return messages > 1 && last > first ? double(messages - 1) / (last - first) : 0.0; }
};
struct BagInfo {
  std::string path;
  std::uintmax_t bytes = 0;
  double start = 0, end = 0;  // bag time, seconds
  std::size_t messages = 0;
  std::vector<TopicInfo> topics;  // sorted by name
  const TopicInfo* find(const std::string& topic) const;
  std::string topic_list() const;  // "/a (sensor_msgs/Image), /b (...)"
};
// Throws a config Error naming the file when it is missing or not a bag.
BagInfo inspect_bag(const std::string& path);

struct BagSourceConfig {
  std::string path;
  // Either a PointCloud2 topic, or colour + depth Image topics with a CameraInfo topic.
  std::string cloud_topic, color_topic, depth_topic, info_topic;
  DepthSettings depth;
  Intrinsics default_intrinsics;          // for clouds without an info_topic
  double sync_tolerance = 0.02;           // seconds between a colour image and its depth image
  std::string pose = "auto";              // auto, none, tf, odometry
  std::string world_frame, camera_frame;  // tf; camera_frame empty = the image's frame_id
  std::string odom_topic;
  Eigen::Isometry3d mounting = Eigen::Isometry3d::Identity();  // base-to-camera (odometry)
  double start = 0, duration = 0;  // seconds from the bag's first message; duration 0 = to the end
  int frame_step = 1;
};

// One sample of the bag, found while enumerating.
struct BagSample {
  std::string id;    // the primary message's header stamp
  double stamp = 0;  // seconds
  std::uint32_t sec = 0, nsec = 0;
  int view = 0;
  ros::Time color_time, depth_time;  // bag (receipt) time of the messages to read (cloud: color_time)
  std::uint32_t depth_sec = 0, depth_nsec = 0;
  int info = -1;  // index of the nearest CameraInfo
  bool has_pose = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string error;  // a data error found while enumerating (no depth partner, no pose)
};

// One frame's messages as they came, from a bag or from live topics.
struct FrameMessages {
  sensor_msgs::ImageConstPtr color, depth;        // images mode
  sensor_msgs::PointCloud2ConstPtr cloud;         // cloud mode (config.cloud_topic set)
  const sensor_msgs::CameraInfo* info = nullptr;  // required for images, optional for clouds
};
// Their Frame (cloud, intrinsics, timestamp; no pose), converted as config `c` says. Data Errors
// read "<origin>: topic T at stamp S: what is wrong", naming the message at fault.
Frame frame_from_messages(const FrameMessages& m, const BagSourceConfig& c, const std::string& origin);

class BagSource {
 public:
  explicit BagSource(BagSourceConfig config);
  ~BagSource();
  // Opens the bag and lists its samples. Config Errors (missing bag, unknown topic, a topic of
  // the wrong type, nothing to read) name the parameter.
  std::vector<BagSample> enumerate();
  // Reads one sample's messages and builds its Frame. Data Errors name the topic and stamp.
  // Safe to call from several threads (the bag file is read under a lock).
  Frame read(const BagSample& s);
  const BagInfo& info() const { return info_; }
  const BagSourceConfig& config() const { return config_; }
  std::string bag_name() const;  // the file name, for messages

 private:
  template <class M>
  boost::shared_ptr<M> fetch(const std::string& topic, ros::Time bag_time, std::uint32_t sec, std::uint32_t nsec);
  std::string where(const std::string& topic, std::uint32_t sec, std::uint32_t nsec) const;

  BagSourceConfig config_;
  BagInfo info_;
  std::vector<sensor_msgs::CameraInfo> infos_;
  std::unique_ptr<rosbag::Bag> bag_;
  std::mutex bag_mutex_;
};

}  // namespace homesight::rosio
