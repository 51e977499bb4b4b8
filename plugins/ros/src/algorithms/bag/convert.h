#pragma once
// ROS messages (deserialised by the ROS libraries) to homesight Frames: a registered colour +
// depth Image pair with its CameraInfo, or a PointCloud2. Errors are data Errors whose message
// says what is wrong with the message; callers prefix the topic and stamp.
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "homesight/types/frame.h"

namespace homesight::rosio {

struct DepthSettings {
  double depth_scale = 0.0;  // depth units per metre; 0 = by encoding (16UC1/mono16: 1000 = mm, 32FC1: 1 = m)
  double min_depth = 0.0, max_depth = 0.0;  // metres; max 0 = no limit
};

// fx fy cx cy from K (row-major 3x3), width and height from the message. Throws when K has no
// focal length.
Intrinsics intrinsics_from(const sensor_msgs::CameraInfo& info);

// The organized cloud of a registered pair, back-projected exactly as io.rgbd does it. Colour:
// rgb8, bgr8, rgba8, bgra8, mono8; depth: 16UC1 / mono16 or 32FC1. Both must have the size of
// the CameraInfo (when it gives one).
Frame frame_from_images(const sensor_msgs::Image& color, const sensor_msgs::Image& depth,
                        const sensor_msgs::CameraInfo& info, const DepthSettings& depth_settings);

// Any PointCloud2 with float x y z (organized when height > 1); colour from an rgb or rgba field
// when there is one, else black. `k` gives fx fy cx cy; width and height come from the cloud.
Frame frame_from_cloud(const sensor_msgs::PointCloud2& msg, const Intrinsics& k);

// "1305031102.175304000": seconds and nanoseconds, the sample id of a message.
std::string stamp_id(std::uint32_t sec, std::uint32_t nsec);
// "<origin>: topic T at stamp S", how errors about one message begin.
std::string message_place(const std::string& origin, const std::string& topic, std::uint32_t sec, std::uint32_t nsec);

}  // namespace homesight::rosio
