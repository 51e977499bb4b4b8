// map.align_to_floor — camera poses re-expressed in a map frame standing on the floor.
#include <optional>

#include "algorithms/floor_map_frame.h"
#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"

namespace homesight::fusion {
namespace {

class AlignToFloor : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Re-expresses each frame's camera pose in a map frame standing on the floor: z up along the floor normal, "
        "z = 0 on the floor, x along the first camera's view direction, origin below it. The first frame of a "
        "sequence with a valid floor plane (e.g. segmentation.calibrate_floor in mode auto) fixes the frame for "
        "the whole sequence. The multi-view nodes associate candidates on the floor plane (x, y) and map.semantic "
        "draws the floor at z = 0 (thesis §5.5 assumes the robot's map), so poses from SLAM or a dataset's own "
        "world frame go through this node first. Frames without a pose are taken as seen from the world origin; "
        "frames before the first floor fail (nothing to align them to).");
    c.input<Frame>("frame", "the frame and its camera-to-world pose");
    c.input<Plane>("plane", "the floor in this frame's camera frame (invalid: none found in this frame)");
    c.output<Frame>("frame", "the same frame, with its camera pose camera-to-map");
    c.ordered();
  }
  void process(ProcessContext& ctx) override {
    const Frame& in = ctx.in<Frame>("frame");
    const Plane& plane = ctx.in<Plane>("plane");
    const Eigen::Isometry3d pose = in.has_pose ? in.camera_pose : Eigen::Isometry3d::Identity();
    const std::string seq = ctx.sample().sequence;
    if (seq != sequence_) {
      sequence_ = seq;
      world_to_map_.reset();
    }
    if (!world_to_map_ && plane.valid) {
      world_to_map_ = floor_map_from(plane.coefficients.cast<double>(), pose);
      if (world_to_map_) first_ = ctx.sample().id;
    }
    if (!world_to_map_)
      throw data_error("no floor seen yet in this sequence: the map frame is fixed by the first frame with a floor")
          .node(ctx.node())
          .port("plane")
          .sample(ctx.sample().id);
    Frame out = in;
    out.camera_pose = *world_to_map_ * pose;
    out.has_pose = true;
    ++aligned_;
    ctx.out("frame", std::move(out));
  }
  void reset() override {
    sequence_.clear();
    world_to_map_.reset();
    first_.clear();
    aligned_ = 0;
  }
  Json report() override {
    Json j{{"aligned", aligned_}, {"reference_frame", first_}};
    if (world_to_map_) {
      const Eigen::Matrix4d m = world_to_map_->matrix();
      Json rows = Json::array();
      for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
      j["world_to_map"] = rows;
    }
    return j;
  }

 private:
  // Ordered: one sample at a time, so no lock.
  std::string sequence_, first_;
  std::optional<Eigen::Isometry3d> world_to_map_;
  std::size_t aligned_ = 0;
};

}  // namespace

void register_align_to_floor(Registry& r) { r.node<AlignToFloor>("map.align_to_floor"); }

}  // namespace homesight::fusion
