#include "algorithms/live/live_feed.h"

#include <algorithm>
#include <cmath>

#include "algorithms/bag/bag_params.h"
#include "homesight/error.h"

namespace homesight::rosio {

LiveFeed* LiveFeed::current = nullptr;

LiveFeed::LiveFeed(ros::NodeHandle& nh, BagSourceConfig config, std::size_t queue, double pose_timeout,
                   std::string sequence)
    : config_(std::move(config)),
      queue_(std::max<std::size_t>(1, queue)),
      pose_timeout_(pose_timeout),
      sequence_(std::move(sequence)) {
  const BagSourceConfig& c = config_;
  const bool cloud_mode = !c.cloud_topic.empty();
  if (cloud_mode && (!c.color_topic.empty() || !c.depth_topic.empty()))
    throw config_error("set either cloud_topic (PointCloud2) or color_topic and depth_topic (Images), not both")
        .param("cloud_topic");
  if (!cloud_mode && (c.color_topic.empty() || c.depth_topic.empty() || c.info_topic.empty()))
    throw config_error("set cloud_topic, or color_topic, depth_topic and info_topic: the topics to subscribe to")
        .param(c.color_topic.empty()   ? "color_topic"
               : c.depth_topic.empty() ? "depth_topic"
                                       : "info_topic");
  pose_ = c.pose;
  if (pose_ == "auto") pose_ = !c.odom_topic.empty() ? "odometry" : !c.world_frame.empty() ? "tf" : "none";
  if (pose_ == "odometry" && c.odom_topic.empty())
    throw config_error("pose: odometry needs odom_topic").param("odom_topic");
  if (pose_ == "tf" && c.world_frame.empty()) throw config_error("pose: tf needs world_frame").param("world_frame");

  const std::uint32_t depth = std::uint32_t(std::max<std::size_t>(10, 2 * queue_));
  if (cloud_mode) {
    cloud_sub_ = nh.subscribe(c.cloud_topic, depth, &LiveFeed::on_cloud, this);
    if (!c.info_topic.empty())
      info_sub_ =
          nh.subscribe<sensor_msgs::CameraInfo>(c.info_topic, 1, [this](const sensor_msgs::CameraInfoConstPtr& i) {
            std::lock_guard<std::mutex> lock(mutex_);
            latest_info_ = i;
          });
  } else {
    color_sub_ = nh.subscribe(c.color_topic, depth, &LiveFeed::on_color, this);
    depth_sub_ = nh.subscribe(c.depth_topic, depth, &LiveFeed::on_depth, this);
    info_sub_ = nh.subscribe(c.info_topic, depth, &LiveFeed::on_info, this);
  }
  if (pose_ == "tf") {
    tf_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(30.0));
    listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
  } else if (pose_ == "odometry") {
    odom_sub_ = nh.subscribe<nav_msgs::Odometry>(c.odom_topic, 100, &LiveFeed::on_odometry, this);
  }
}

void LiveFeed::on_color(const ros::MessageEvent<sensor_msgs::Image const>& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  colors_.push_back({e.getConstMessage(), e.getReceiptTime()});
  pair_images();
}

void LiveFeed::on_depth(const ros::MessageEvent<sensor_msgs::Image const>& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  depths_.push_back({e.getConstMessage(), e.getReceiptTime()});
  pair_images();
}

void LiveFeed::on_info(const ros::MessageEvent<sensor_msgs::CameraInfo const>& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  infos_.push_back({e.getConstMessage(), e.getReceiptTime()});
  pair_images();
}

void LiveFeed::pair_images() {
  const double tol = config_.sync_tolerance;
  while (!colors_.empty()) {
    const Received<sensor_msgs::Image>& c = colors_.front();
    const double t = c.stamp();
    const bool depth_ready = !depths_.empty() && depths_.back().stamp() >= t;
    const bool info_ready = !infos_.empty() && infos_.back().stamp() >= t;
    if (!depth_ready || !info_ready) {
      // A colour image whose partners never come must not hold up the ones after it.
      if (colors_.size() > 2 * queue_ + 8)
        colors_.pop_front(), ++stats_.received, ++stats_.unpaired;
      else
        break;
      continue;
    }
    const Received<sensor_msgs::Image>* best = nullptr;
    double best_dt = tol;
    for (const auto& d : depths_)
      if (const double dt = std::abs(d.stamp() - t); dt <= best_dt) best_dt = dt, best = &d;
    const Received<sensor_msgs::CameraInfo>* info = nullptr;
    double info_dt = 1e300;
    for (const auto& i : infos_)
      if (const double dt = std::abs(i.stamp() - t); dt < info_dt) info_dt = dt, info = &i;
    if (!best) {
      ROS_WARN_STREAM("homesight: colour image at stamp " << stamp_id(c.msg->header.stamp.sec, c.msg->header.stamp.nsec)
                                                          << " on " << config_.color_topic << " has no depth image on "
                                                          << config_.depth_topic << " within sync_tolerance " << tol
                                                          << " s; skipped");
      ++stats_.received, ++stats_.unpaired;
    } else {
      Pending p;
      p.messages.color = c.msg;
      p.messages.depth = best->msg;
      p.info = info->msg;
      p.receipt = c.receipt;
      p.frame_id = c.msg->header.frame_id;
      p.sec = c.msg->header.stamp.sec, p.nsec = c.msg->header.stamp.nsec;
      arrive(std::move(p));
    }
    colors_.pop_front();
    // Partners older than any colour image still to pair can go (keep the nearest info).
    const double keep = colors_.empty() ? t : std::min(t, colors_.front().stamp());
    while (depths_.size() > 1 && depths_.front().stamp() < keep - tol) depths_.pop_front();
    while (infos_.size() > 1 && infos_[1].stamp() <= keep) infos_.pop_front();
  }
}

void LiveFeed::on_cloud(const ros::MessageEvent<sensor_msgs::PointCloud2 const>& cloud) {
  Pending p;
  p.messages.cloud = cloud.getConstMessage();
  p.receipt = cloud.getReceiptTime();
  p.frame_id = p.messages.cloud->header.frame_id;
  p.sec = p.messages.cloud->header.stamp.sec, p.nsec = p.messages.cloud->header.stamp.nsec;
  std::lock_guard<std::mutex> lock(mutex_);
  p.info = latest_info_;
  arrive(std::move(p));
}

void LiveFeed::on_odometry(const nav_msgs::OdometryConstPtr& o) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  const auto& q = o->pose.pose.orientation;
  base.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  base.translation() = Eigen::Vector3d(o->pose.pose.position.x, o->pose.pose.position.y, o->pose.pose.position.z);
  std::lock_guard<std::mutex> lock(mutex_);
  const double t = o->header.stamp.toSec();
  auto at = std::upper_bound(odom_.begin(), odom_.end(), t, [](double s, const StampedPose& a) { return s < a.first; });
  odom_.insert(at, {t, base});
  if (odom_.size() > 4000) odom_.erase(odom_.begin(), odom_.begin() + 1000);
  changed_.notify_all();
}

void LiveFeed::arrive(Pending p) {
  ++stats_.received;
  if (shutdown_) {
    ++stats_.dropped;
    return;
  }
  waiting_.push_back(std::move(p));
  while (waiting_.size() > queue_) {
    waiting_.pop_front();
    ++stats_.dropped;
  }
  changed_.notify_all();
}

bool LiveFeed::next(std::size_t index, SampleInfo& s) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return shutdown_ || (index == next_index_ && !waiting_.empty()); });
  if (shutdown_) return false;
  Pending p = std::move(waiting_.front());
  waiting_.pop_front();
  ++next_index_;
  ++stats_.taken;
  s.id = stamp_id(p.sec, p.nsec);
  s.sequence = sequence_;
  s.view = int(index);
  s.identity = "live:" + (config_.cloud_topic.empty() ? config_.color_topic : config_.cloud_topic) + "@" + s.id;
  s.meta["timestamp"] = ros::Time(p.sec, p.nsec).toSec();
  s.meta["frame_id"] = config_.camera_frame.empty() ? p.frame_id : config_.camera_frame;
  receipts_[index] = p.receipt;
  taken_.emplace(index, std::move(p));
  changed_.notify_all();
  return true;
}

bool LiveFeed::pose_at(const Pending& p, Eigen::Isometry3d& pose, std::string& why) {
  const ros::Time stamp(p.sec, p.nsec);
  if (pose_ == "tf") {
    const std::string camera = config_.camera_frame.empty() ? p.frame_id : config_.camera_frame;
    // The transform for this stamp may still be on its way: wait for it, then let tf2 interpolate.
    std::string err;
    tf_->canTransform(config_.world_frame, camera, stamp, ros::Duration(pose_timeout_), &err);
    why = tf_pose(*tf_, config_.world_frame, camera, stamp, pose);
    return why.empty();
  }
  const double t = stamp.toSec();
  std::unique_lock<std::mutex> lock(mutex_);
  // Interpolation needs odometry after the stamp: wait for it, up to pose_timeout.
  changed_.wait_for(lock, std::chrono::duration<double>(pose_timeout_),
                    [&] { return shutdown_ || (!odom_.empty() && odom_.back().first >= t); });
  why = odometry_pose(odom_, t, config_.mounting, config_.sync_tolerance, pose);
  return why.empty();
}

Frame LiveFeed::take(std::size_t index) {
  Pending p;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = taken_.find(index);
    if (it == taken_.end()) throw internal_error("ros.live: sample " + std::to_string(index) + " was not received");
    p = std::move(it->second);
    taken_.erase(it);
  }
  p.messages.info = p.info.get();
  Frame f = frame_from_messages(p.messages, config_, "live");
  f.timestamp = ros::Time(p.sec, p.nsec).toSec();
  if (pose_ != "none") {
    std::string why;
    f.has_pose = pose_at(p, f.camera_pose, why);
    if (!f.has_pose)
      throw data_error(message_place("live", pose_ == "tf" ? "/tf" : config_.odom_topic, p.sec, p.nsec) + ": " + why);
  }
  return f;
}

ros::Time LiveFeed::receipt(std::size_t index) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = receipts_.find(index);
  if (it == receipts_.end()) return ros::Time();
  const ros::Time t = it->second;
  receipts_.erase(it);
  return t;
}

void LiveFeed::shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutdown_ = true;
    stats_.dropped += waiting_.size();
    waiting_.clear();
  }
  changed_.notify_all();
}

LiveStats LiveFeed::stats() {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace homesight::rosio
