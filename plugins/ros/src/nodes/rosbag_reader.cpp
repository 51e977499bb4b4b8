// ros.bag (formerly io.rosbag): a ROS 1 bag as a sequence of Frames — a PointCloud2 topic, or colour + depth Image
// topics with their CameraInfo — with camera poses from /tf or from odometry and a fixed mounting.
#include <filesystem>
#include <memory>

#include "algorithms/bag/bag_params.h"
#include "algorithms/bag/bag_source.h"
#include "algorithms/formats/files.h"
#include "homesight/alias.h"
#include "homesight/error.h"
#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "nodes/sample_table.h"

namespace homesight::rosio {

namespace {

class RosbagReader : public SourceNode {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Reads a ROS 1 bag as organized Frames: colour + depth sensor_msgs/Image topics with their CameraInfo "
        "(synchronised by header stamp within sync_tolerance), or a sensor_msgs/PointCloud2 topic. Camera poses from "
        "/tf (world_frame, camera_frame; interpolated at the stamp) or from nav_msgs/Odometry and a fixed mounting. "
        "Sample id = the header stamp (sec.nsec). `homesight bag BAG` lists a bag's topics.");
    c.output<Frame>("frame",
                    "organized XYZRGBA cloud, intrinsics from CameraInfo, camera-to-world pose when known, timestamp");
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
      i.identity =
          identity + ";" + (cloud ? config_.cloud_topic : config_.color_topic + "+" + config_.depth_topic) + "@" + s.id;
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

void register_rosbag_reader(Registry& r) {
  r.node<RosbagReader>("ros.bag");
  alias_node(r, "io.rosbag", "ros.bag");  // its name until the node type prefix became the plugin name
}

}  // namespace homesight::rosio
