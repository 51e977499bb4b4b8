// multiview.position (thesis §5.5) and multiview.sectors (§6.3.4, figure 6-5): multi-view fusion
// of one robot run's candidates by where they stand in the map. Both are `ordered`.
#include <map>

#include "algorithms/ground_truth.h"
#include "algorithms/multiview_map.h"
#include "algorithms/view_decision.h"
#include "homesight/params.h"
#include "homesight/registry.h"
#include "homesight/types/detection.h"
#include "homesight/types/frame.h"
#include "homesight/types/segment.h"

namespace homesight::fusion {
namespace {

class MultiviewBase : public Node {
 public:
  static void declare_common(Contract& c) {
    c.ordered();
    c.input<Frame>("frame",
                   "the frame: its camera pose (camera-to-map) places the candidates; its instance image, "
                   "when present, gives the ground truth for the recall in results.json");
    c.input<Segments>("segments", "the frame's object candidates (centroids in the camera frame, point counts)");
    c.input<ScoresList>("scores",
                        "one Scores per segment (a classifier's or a multi-modal fusion's answer); "
                        "unconnected: the candidates are only associated, every map object unlabelled")
        .optional();
    c.output<SemanticMap>("map",
                          "the sequence's map after this frame: every object with id, position, views, "
                          "fused scores and label (\"\" unknown, \"undecided\" on a tie)");
    c.output<Detections>("detections",
                         "per candidate, the current decision: its object's label, confidence and "
                         "fused scores, the object's map position, the candidate's point count");
    c.output<ViewDecisions>("decisions",
                            "per candidate: the map object it joined, its sector, the object's label "
                            "after this frame and the view's own label (for map.semantic)");
    c.param_float("association_radius", 0.30,
                  "a candidate joins the nearest map object at most this far away, else "
                  "starts a new one (thesis §5.5)")
        .unit("m")
        .min(0.0);
    c.param_enum("association_space", "floor", {"floor", "3d"},
                 "where the association distance is measured: floor = in the map's floor plane (x, y), robust to "
                 "partial views that shift a centroid's height; 3d = Euclidean in the map frame");
    c.param_int("min_views", 1,
                "an object seen in fewer views stays unknown (its label withheld, in the map, the "
                "detections and the recall): one view may be an artefact or background")
        .min(1);
    c.param_float("truth_min_fraction", 0.5,
                  "ground truth (recall only): a candidate shows the object whose instance "
                  "covers at least this fraction of its points, else nothing")
        .range(0.0, 1.0);
  }
  void configure(const Params& p) override {
    config_.association_radius = p.number("association_radius");
    config_.planar = p.string("association_space") == "floor";
    config_.min_views = std::size_t(p.integer("min_views"));
    truth_fraction_ = p.number("truth_min_fraction");
  }
  void process(ProcessContext& ctx) override {
    const Frame& frame = ctx.in<Frame>("frame");
    const Segments& segs = ctx.in<Segments>("segments");
    const ScoresList unlabelled(ctx.has("scores") ? 0 : segs.size());
    const ScoresList& scores = ctx.has("scores") ? ctx.in<ScoresList>("scores") : unlabelled;
    if (!frame.has_pose)
      throw data_error("the frame has no camera pose: multi-view fusion needs each frame's camera-to-map pose")
          .node(ctx.node())
          .port("frame")
          .sample(ctx.sample().id);
    if (scores.size() != segs.size())
      throw data_error("'scores' has " + std::to_string(scores.size()) + " entries for " + std::to_string(segs.size()) +
                       " segments: wire the classifier of these segments")
          .node(ctx.node())
          .port("scores")
          .sample(ctx.sample().id);
    const std::string seq = ctx.sample().sequence.empty() ? "sequence" : ctx.sample().sequence;
    auto it = maps_.find(seq);
    if (it == maps_.end()) it = maps_.emplace(seq, MultiviewMap(config_)).first;
    MultiviewMap& map = it->second;

    const auto names = object_names(ctx.sample().meta);
    std::vector<ViewInput> views(segs.size());
    for (std::size_t k = 0; k < segs.size(); ++k) {
      views[k].position = frame.camera_pose * segs[k].centroid.cast<double>();
      views[k].points = segs[k].point_count();
      views[k].scores = scores[k];
      views[k].truth = truth_label(frame, segs[k], names, truth_fraction_);
    }
    const Eigen::Vector3d robot = frame.camera_pose.translation();
    const auto added = map.add_frame(robot, views);

    SemanticMap sm = map.to_semantic_map(seq);
    Detections dets;
    ViewDecisions decs;
    decs.sequence = seq;
    for (std::size_t k = 0; k < added.size(); ++k) {
      const MapObject& obj = sm.objects[std::size_t(added[k].object)];
      Detection d;
      d.segment = int(k);
      d.label = obj.label;
      d.confidence = added[k].object_decision.confidence;
      d.scores = obj.scores;
      d.position = obj.position;
      d.point_count = views[k].points;
      dets.push_back(std::move(d));
      ViewDecision v;
      v.segment = int(k);
      v.object = added[k].object;
      v.sector = added[k].sector;
      v.label = obj.label;
      v.confidence = added[k].object_decision.confidence;
      v.view_label = map_label(added[k].view_decision);
      v.position = views[k].position;
      v.point_count = views[k].points;
      decs.views.push_back(std::move(v));
    }
    ctx.out("map", std::move(sm));
    ctx.out("detections", std::move(dets));
    ctx.out("decisions", std::move(decs));
  }
  void reset() override { maps_.clear(); }
  Json report() override {
    Json seqs = Json::object();
    MultiviewMap::Recall total;
    std::size_t objects = 0;
    for (const auto& [name, map] : maps_) {
      seqs[name] = map.report();
      total.add(map.recall());
      objects += map.objects().size();
    }
    Json j{{"association_radius", config_.association_radius}, {"sequences", seqs.size()}, {"objects", objects}};
    if (config_.sectors) j["sectors"] = config_.sector_count;
    if (total.views) j["recall"] = total.json();
    j["by_sequence"] = std::move(seqs);
    return j;
  }

 protected:
  MultiviewConfig config_;
  double truth_fraction_ = 0.5;
  std::map<std::string, MultiviewMap> maps_;  // by sequence, in name order
};

class Position : public MultiviewBase {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Multi-view fusion by position (thesis §5.5): each candidate's centroid goes into the map frame through "
        "the frame's camera pose and joins the nearest map object within association_radius, or starts a new "
        "one; an object's position is the point-count-weighted mean of its views' centroids and its scores the "
        "average of its views' scores weighted by their point counts; its label is the arg-max, \"undecided\" on "
        "a tie, unknown when all scores are 0. One map per sequence (SampleInfo::sequence); ordered, so the map "
        "is the same for any --threads. results.json: per sequence the map objects (id, label, confidence, "
        "position, views, scores) and, when the frames carry ground truth (simulator), recall: single_view "
        "(each view's own arg-max), multi_view (the final label of the object each view joined), "
        "multi_view_online (its label right after that frame) and object_recall.");
    declare_common(c);
  }
};

class Sectors : public MultiviewBase {
 public:
  static void declare(Contract& c) {
    c.doc(
        "Multi-view fusion by sector (thesis §6.3.4, figure 6-5): association as multiview.position (§5.5); the "
        "space around each map object is cut into `sectors` equal angular sectors (from the map's +x axis, "
        "counter-clockwise) by the robot's position seen from the object; views average within their sector "
        "(weighted by point count) and the object's scores are the mean over its non-empty sectors, so a robot "
        "standing in front of an object for many frames casts one vote, not many. Label: arg-max, \"undecided\" "
        "on a tie, unknown when all scores are 0. Sectors are recomputed from the object's current position. "
        "Ordered; results.json as multiview.position plus each object's per-sector views and scores.");
    declare_common(c);
    c.param_int("sectors", 12, "number of sectors around each object (thesis §6.3.4)").range(1, 360);
  }
  void configure(const Params& p) override {
    MultiviewBase::configure(p);
    config_.sectors = true;
    config_.sector_count = int(p.integer("sectors"));
  }
};

}  // namespace

void register_multiview(Registry& r) {
  r.type<ViewDecisions>(
      "Per candidate of a frame: the multi-view map object it joined and that object's current label",
      [](const ViewDecisions& d) {
        Json a = Json::array();
        for (const auto& v : d.views) {
          Json j = to_json(v);
          j["sequence"] = d.sequence;
          a.push_back(std::move(j));
        }
        return a;
      },
      {}, {}, /*is_list=*/true);
  r.node<Position>("multiview.position");
  r.node<Sectors>("multiview.sectors");
}

}  // namespace homesight::fusion
