#include "algorithms/bag/bag_source.h"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "algorithms/bag/poses.h"
#include "algorithms/formats/files.h"
#include "homesight/error.h"

namespace homesight::rosio {
namespace {

std::string base_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

void open_bag(rosbag::Bag& bag, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw config_error("bag " + path + (std::filesystem::exists(path, ec) ? " is not a file" : " does not exist"));
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw config_error("cannot read bag " + path + ": " + e.what());
  }
}

Eigen::Isometry3d to_isometry(const geometry_msgs::Pose& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(t.position.x, t.position.y, t.position.z);
  Eigen::Quaterniond q(t.orientation.w, t.orientation.x, t.orientation.y, t.orientation.z);
  p.linear() = q.normalized().toRotationMatrix();
  return p;
}

struct Stamped {
  std::uint32_t sec = 0, nsec = 0;
  double stamp = 0;
  ros::Time bag_time;
  std::string frame_id;
};

}  // namespace

const TopicInfo* BagInfo::find(const std::string& topic) const {
  for (const auto& t : topics)
    if (t.name == topic) return &t;
  return nullptr;
}

std::string BagInfo::topic_list() const {
  std::string s;
  for (const auto& t : topics) s += (s.empty() ? "" : ", ") + t.name + " (" + t.type + ")";
  return s.empty() ? "none" : s;
}

BagInfo inspect_bag(const std::string& path) {
  rosbag::Bag bag;
  open_bag(bag, path);
  BagInfo info;
  info.path = path;
  std::error_code ec;
  info.bytes = std::filesystem::file_size(path, ec);
  rosbag::View all(bag);
  std::map<std::string, TopicInfo> topics;
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    TopicInfo& t = topics[c->topic];
    t.name = c->topic;
    t.type = c->datatype;
  }
  for (auto& [name, t] : topics) {
    rosbag::View v(bag, rosbag::TopicQuery(name));
    t.messages = v.size();
    if (t.messages) t.first = v.getBeginTime().toSec(), t.last = v.getEndTime().toSec();
    info.messages += t.messages;
    info.topics.push_back(t);
  }
  if (info.messages) info.start = all.getBeginTime().toSec(), info.end = all.getEndTime().toSec();
  return info;
}

BagSource::BagSource(BagSourceConfig config) : config_(std::move(config)) {}
BagSource::~BagSource() = default;

std::string BagSource::bag_name() const { return base_name(config_.path); }

std::string BagSource::where(const std::string& topic, std::uint32_t sec, std::uint32_t nsec) const {
  return message_place(bag_name(), topic, sec, nsec);
}

std::vector<BagSample> BagSource::enumerate() {
  const BagSourceConfig& c = config_;
  if (c.path.empty()) throw config_error("set path (a .bag file)").param("path");
  try {
    info_ = inspect_bag(c.path);
  } catch (Error& e) {
    throw e.param("path");
  }
  auto bag = std::make_unique<rosbag::Bag>();
  open_bag(*bag, c.path);

  const bool cloud_mode = !c.cloud_topic.empty();
  if (cloud_mode && (!c.color_topic.empty() || !c.depth_topic.empty()))
    throw config_error("set either cloud_topic (PointCloud2) or color_topic and depth_topic (Images), not both")
        .param("cloud_topic");
  if (!cloud_mode && (c.color_topic.empty() || c.depth_topic.empty() || c.info_topic.empty()))
    throw config_error(
        "set cloud_topic, or color_topic, depth_topic and info_topic (this bag's topics: " + info_.topic_list() + ")")
        .param(c.color_topic.empty()   ? "color_topic"
               : c.depth_topic.empty() ? "depth_topic"
                                       : "info_topic");
  auto require = [&](const std::string& topic, const std::string& param, const std::string& type) {
    if (topic.empty()) return;
    const TopicInfo* t = info_.find(topic);
    if (!t)
      throw config_error("topic " + topic + " is not in " + bag_name() + "; its topics: " + info_.topic_list())
          .param(param);
    if (t->type != type)
      throw config_error("topic " + topic + " in " + bag_name() + " is " + t->type + ", not " + type).param(param);
    if (t->messages == 0) throw config_error("topic " + topic + " in " + bag_name() + " has no messages").param(param);
  };
  require(c.cloud_topic, "cloud_topic", "sensor_msgs/PointCloud2");
  require(c.color_topic, "color_topic", "sensor_msgs/Image");
  require(c.depth_topic, "depth_topic", "sensor_msgs/Image");
  require(c.info_topic, "info_topic", "sensor_msgs/CameraInfo");
  require(c.odom_topic, "odom_topic", "nav_msgs/Odometry");

  std::string pose = c.pose;
  const bool has_tf = info_.find("/tf") || info_.find("/tf_static");
  if (pose == "auto") pose = !c.odom_topic.empty() ? "odometry" : (!c.world_frame.empty() && has_tf) ? "tf" : "none";
  if (pose == "odometry" && c.odom_topic.empty())
    throw config_error("pose: odometry needs odom_topic").param("odom_topic");
  if (pose == "tf" && c.world_frame.empty()) throw config_error("pose: tf needs world_frame").param("world_frame");
  if (pose == "tf" && !has_tf)
    throw config_error("pose: tf but " + bag_name() +
                       " has neither /tf nor /tf_static; its topics: " + info_.topic_list())
        .param("pose");

  // The window: start and duration count from the bag's first message (receipt time).
  const double t0 = info_.start + c.start;
  const double t1 = c.duration > 0 ? t0 + c.duration : info_.end;
  if (c.start > 0 && t0 > info_.end)
    throw config_error("start " + std::to_string(c.start) + " s is past the bag's end (" +
                       std::to_string(info_.end - info_.start) + " s)")
        .param("start");
  const ros::Time b0 = ros::Time(std::max(t0, info_.start)), b1 = ros::Time(std::max(t1, info_.start));

  // Header stamps (and frame ids) of a topic's messages in the window. Deserialising each
  // message is what reading its header takes; the bag index has only receipt times.
  auto headers = [&](const std::string& topic, bool whole_bag) {
    std::vector<Stamped> out;
    rosbag::View v = whole_bag ? rosbag::View(*bag, rosbag::TopicQuery(topic))
                               : rosbag::View(*bag, rosbag::TopicQuery(topic), b0, b1);
    for (const rosbag::MessageInstance& m : v) {
      Stamped s;
      s.bag_time = m.getTime();
      try {
        if (auto img = m.instantiate<sensor_msgs::Image>()) {
          s.sec = img->header.stamp.sec, s.nsec = img->header.stamp.nsec, s.frame_id = img->header.frame_id;
        } else if (auto pc = m.instantiate<sensor_msgs::PointCloud2>()) {
          s.sec = pc->header.stamp.sec, s.nsec = pc->header.stamp.nsec, s.frame_id = pc->header.frame_id;
        }
      } catch (const std::exception& e) {
        // A message that does not deserialise keeps its receipt time as its stamp: its sample
        // fails with the error when read.
        s.sec = m.getTime().sec, s.nsec = m.getTime().nsec;
      }
      s.stamp = ros::Time(s.sec, s.nsec).toSec();
      out.push_back(s);
    }
    return out;
  };

  std::vector<Stamped> primary = headers(cloud_mode ? c.cloud_topic : c.color_topic, false);
  std::vector<Stamped> depth;
  if (!cloud_mode) depth = headers(c.depth_topic, true);
  std::sort(depth.begin(), depth.end(), [](const Stamped& a, const Stamped& b) { return a.stamp < b.stamp; });

  infos_.clear();
  if (!c.info_topic.empty()) {
    for (const rosbag::MessageInstance& m : rosbag::View(*bag, rosbag::TopicQuery(c.info_topic))) {
      try {
        if (auto ci = m.instantiate<sensor_msgs::CameraInfo>()) infos_.push_back(*ci);
      } catch (const std::exception& e) {
        throw config_error(where(c.info_topic, m.getTime().sec, m.getTime().nsec) + ": " + e.what())
            .param("info_topic");
      }
    }
  }

  // Poses: every /tf and /tf_static transform in one tf2 buffer whose cache spans the bag, so
  // lookups anywhere in it interpolate between the transforms around the stamp.
  std::unique_ptr<tf2::BufferCore> tf;
  std::vector<StampedPose> odom;
  if (pose == "tf") {
    tf = std::make_unique<tf2::BufferCore>(ros::Duration(std::max(10.0, info_.end - info_.start + 10.0)));
    for (const char* topic : {"/tf", "/tf_static"}) {
      if (!info_.find(topic)) continue;
      for (const rosbag::MessageInstance& m : rosbag::View(*bag, rosbag::TopicQuery(topic))) {
        try {
          auto msg = m.instantiate<tf2_msgs::TFMessage>();
          if (!msg) continue;
          for (const auto& t : msg->transforms) tf->setTransform(t, "bag", std::string(topic) == "/tf_static");
        } catch (const std::exception& e) {
          throw config_error(where(topic, m.getTime().sec, m.getTime().nsec) + ": " + e.what()).param("pose");
        }
      }
    }
  } else if (pose == "odometry") {
    for (const rosbag::MessageInstance& m : rosbag::View(*bag, rosbag::TopicQuery(c.odom_topic))) {
      try {
        if (auto o = m.instantiate<nav_msgs::Odometry>())
          odom.emplace_back(o->header.stamp.toSec(), to_isometry(o->pose.pose));
      } catch (const std::exception& e) {
        throw config_error(where(c.odom_topic, m.getTime().sec, m.getTime().nsec) + ": " + e.what())
            .param("odom_topic");
      }
    }
    std::sort(odom.begin(), odom.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  }

  std::vector<BagSample> out;
  std::map<std::string, int> seen;
  int k = -1;
  for (const Stamped& p : primary) {
    ++k;
    if (k % std::max(1, c.frame_step)) continue;
    BagSample s;
    s.sec = p.sec, s.nsec = p.nsec, s.stamp = p.stamp;
    s.id = stamp_id(p.sec, p.nsec);
    if (int n = ++seen[s.id]; n > 1) {
      s.id += "#" + std::to_string(n);
      s.error =
          where(cloud_mode ? c.cloud_topic : c.color_topic, p.sec, p.nsec) + ": another message has the same stamp";
    }
    s.view = int(out.size());
    s.color_time = p.bag_time;
    if (!cloud_mode && s.error.empty()) {
      auto best = depth.end();
      double best_dt = c.sync_tolerance;
      for (auto it = depth.begin(); it != depth.end(); ++it) {
        const double dt = std::abs(it->stamp - p.stamp);
        if (dt <= best_dt) best_dt = dt, best = it;
      }
      if (best == depth.end()) {
        s.error = where(c.color_topic, p.sec, p.nsec) + ": no depth image on " + c.depth_topic +
                  " within sync_tolerance " + std::to_string(c.sync_tolerance) + " s";
      } else {
        s.depth_time = best->bag_time, s.depth_sec = best->sec, s.depth_nsec = best->nsec;
      }
    }
    if (!infos_.empty()) {
      double best_dt = 1e300;
      for (std::size_t i = 0; i < infos_.size(); ++i) {
        const double dt = std::abs(infos_[i].header.stamp.toSec() - p.stamp);
        if (dt < best_dt) best_dt = dt, s.info = int(i);
      }
    }
    if (s.error.empty() && tf) {
      const std::string camera = c.camera_frame.empty() ? p.frame_id : c.camera_frame;
      const std::string why = tf_pose(*tf, c.world_frame, camera, ros::Time(p.sec, p.nsec), s.pose);
      s.has_pose = why.empty();
      if (!why.empty()) s.error = where("/tf", p.sec, p.nsec) + ": " + why;
    } else if (s.error.empty() && pose == "odometry") {
      const std::string why = odometry_pose(odom, p.stamp, c.mounting, c.sync_tolerance, s.pose);
      s.has_pose = why.empty();
      if (!why.empty()) s.error = where(c.odom_topic, p.sec, p.nsec) + ": " + why;
    }
    out.push_back(std::move(s));
  }
  if (out.empty())
    throw config_error("no messages on " + (cloud_mode ? c.cloud_topic : c.color_topic) + " between " +
                       std::to_string(c.start) + " s and " +
                       (c.duration > 0 ? std::to_string(c.start + c.duration) + " s" : std::string("the end")) +
                       " of " + bag_name())
        .param("start");
  std::lock_guard<std::mutex> lock(bag_mutex_);
  bag_ = std::move(bag);
  return out;
}

template <class M>
boost::shared_ptr<M> BagSource::fetch(const std::string& topic, ros::Time bag_time, std::uint32_t sec,
                                      std::uint32_t nsec) {
  std::lock_guard<std::mutex> lock(bag_mutex_);
  if (!bag_) throw internal_error("ros.bag: read before enumerate");
  rosbag::View v(*bag_, rosbag::TopicQuery(topic), bag_time, bag_time);
  boost::shared_ptr<M> first;
  for (const rosbag::MessageInstance& m : v) {
    boost::shared_ptr<M> msg;
    try {
      msg = m.instantiate<M>();
    } catch (const std::exception& e) {
      throw data_error(where(topic, sec, nsec) + ": the message does not deserialise: " + e.what());
    }
    if (!msg) continue;
    if (msg->header.stamp.sec == sec && msg->header.stamp.nsec == nsec) return msg;
    if (!first) first = msg;
  }
  if (first) return first;  // the stamp could not be read while enumerating: the message there
  throw data_error(where(topic, sec, nsec) + ": message missing from the bag");
}

Frame BagSource::read(const BagSample& s) {
  if (!s.error.empty()) throw data_error(s.error);
  const BagSourceConfig& c = config_;
  FrameMessages m;
  if (!c.cloud_topic.empty()) {
    m.cloud = fetch<sensor_msgs::PointCloud2>(c.cloud_topic, s.color_time, s.sec, s.nsec);
  } else {
    m.color = fetch<sensor_msgs::Image>(c.color_topic, s.color_time, s.sec, s.nsec);
    m.depth = fetch<sensor_msgs::Image>(c.depth_topic, s.depth_time, s.depth_sec, s.depth_nsec);
  }
  if (s.info >= 0) m.info = &infos_[std::size_t(s.info)];
  Frame f = frame_from_messages(m, c, bag_name());
  f.camera_pose = s.pose;
  f.has_pose = s.has_pose;
  f.timestamp = s.stamp;
  return f;
}

// The conversion ros.bag and the live node share: errors name the message at fault.
Frame frame_from_messages(const FrameMessages& m, const BagSourceConfig& c, const std::string& origin) {
  Frame f;
  if (m.cloud) {
    const auto& st = m.cloud->header.stamp;
    Intrinsics k = c.default_intrinsics;
    try {
      if (m.info) k = intrinsics_from(*m.info);
      f = frame_from_cloud(*m.cloud, k);
    } catch (Error& e) {
      throw data_error(message_place(origin, c.cloud_topic, st.sec, st.nsec) + ": " + e.what());
    }
    return f;
  }
  if (!m.color || !m.depth) throw internal_error(origin + ": a frame without its colour or depth image");
  const auto& st = m.color->header.stamp;
  const auto& dt = m.depth->header.stamp;
  if (!m.info) throw data_error(message_place(origin, c.info_topic, st.sec, st.nsec) + ": no CameraInfo");
  try {
    intrinsics_from(*m.info);
  } catch (Error& e) {
    throw data_error(message_place(origin, c.info_topic, m.info->header.stamp.sec, m.info->header.stamp.nsec) + ": " +
                     e.what());
  }
  try {
    f = frame_from_images(*m.color, *m.depth, *m.info, c.depth);
  } catch (Error& e) {
    const std::string what = e.what();
    const bool depth_fault = what.rfind("depth", 0) == 0;
    throw data_error(depth_fault ? message_place(origin, c.depth_topic, dt.sec, dt.nsec) + ": " + what
                                 : message_place(origin, c.color_topic, st.sec, st.nsec) + ": " + what);
  }
  return f;
}

}  // namespace homesight::rosio
