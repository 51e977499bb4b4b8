#pragma once
// One sequence's map of objects as multi-view fusion builds it: association by position (thesis
// §5.5) and score fusion by point-count-weighted average (§5.5) or by sector (§6.3.4, figure 6-5).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/types/scores.h"
#include "homesight/types/semantic_map.h"
#include "algorithms/score_math.h"

namespace homesight::fusion {

struct MultiviewConfig {
  double association_radius = 0.30;  // metres (§5.5)
  bool planar = true;                // distances in the floor plane (map x, y) rather than in 3-D
  bool sectors = false;              // §6.3.4 sector fusion instead of the §5.5 average
  int sector_count = 12;             // §6.3.4
  std::size_t min_views = 1;         // objects seen in fewer views stay unknown
};

// One candidate of one frame.
struct ViewInput {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // map frame
  std::size_t points = 0;
  Scores scores;
  std::string truth;  // ground-truth label ("" = none known)
};

struct FusedObject {
  int id = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::size_t views = 0;
  Eigen::VectorXf scores;                      // on the map's label axis
  std::vector<Eigen::VectorXf> sector_scores;  // sectors: per sector (zero vector when empty)
  std::vector<std::size_t> sector_views;       // sectors: views per sector
  Decision decision;
  std::size_t best_view = 0;  // index (in the map's views) of the view with the most points
};

class MultiviewMap {
 public:
  explicit MultiviewMap(MultiviewConfig config = {}) : config_(config) {}

  struct Added {
    int object = -1;
    int sector = -1;  // sectors: the sector the view falls in, from the object's position after the frame
    Decision object_decision, view_decision;
  };
  // Adds one frame's candidates (in segment order), seen with the robot (camera) at `robot`.
  // §5.5: each candidate joins the nearest map object within the association radius (objects
  // made by earlier candidates of the same frame included), or starts a new one.
  std::vector<Added> add_frame(const Eigen::Vector3d& robot, const std::vector<ViewInput>& views);

  std::vector<FusedObject> objects() const;
  FusedObject fused(std::size_t object_index) const;
  const LabelAxis& labels() const { return axis_; }
  std::size_t frames() const { return frames_; }
  std::size_t view_count() const { return views_.size(); }

  // The map as the shared type: label "" = unknown, "undecided" on a tie.
  SemanticMap to_semantic_map(const std::string& sequence) const;
  // Objects (id, label, confidence, position, views, sectors, scores) and, where views carry
  // ground truth, recall: single_view (each view's own answer), multi_view (the final label of the
  // object each view joined), multi_view_online (the object's label right after that frame),
  // objects (each true object: the label of the map object holding most of its views).
  Json report() const;
  struct Recall {
    std::size_t views = 0, single = 0, multi = 0, online = 0, objects = 0, objects_correct = 0;
    void add(const Recall& o);
    Json json() const;
  };
  Recall recall() const;

  // The sector (0..count-1) of a robot position around an object: the angle of the robot seen from
  // the object, atan2(dy, dx) in the map's floor plane, in [0, 2π), cut into `count` equal sectors
  // starting at the map's +x axis.
  static int sector_of(const Eigen::Vector3d& robot, const Eigen::Vector3d& object, int count);

 private:
  struct View {
    Eigen::Vector3d position, robot;
    std::size_t points = 0;
    Eigen::VectorXf scores;  // on the axis as it was when the view came (padded when read)
    std::string truth, own_label, online_label;
    int object = -1;
  };
  struct Object {
    int id = -1;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double weight = 0;  // points so far
    std::vector<std::size_t> views;
  };
  double distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  FusedObject fuse(std::size_t object_index) const;

  MultiviewConfig config_;
  LabelAxis axis_;
  std::vector<View> views_;
  std::vector<Object> objects_;
  std::size_t frames_ = 0;
  // fused() per object until a frame adds a view to it or a label to the axis.
  mutable std::vector<std::optional<FusedObject>> fused_;
};

// Label text for files and pictures: "unknown" for "".
inline std::string label_text(const std::string& label) { return label.empty() ? kUnknown : label; }
// The decision as a MapObject/Detection label ("" unknown, "undecided" on a tie).
inline std::string map_label(const Decision& d) { return d.kind == DecisionKind::Unknown ? "" : d.label; }

}  // namespace homesight::fusion
