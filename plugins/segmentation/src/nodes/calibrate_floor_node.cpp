// segmentation.calibrate_floor — the floor plane (thesis §4.3.1).
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

#include "algorithms/floor_calibration.h"
#include "homesight/json.h"
#include "homesight/registry.h"
#include "nodes/node_support.h"

namespace homesight::seg {
namespace {

class CalibrateFloor : public Node {
 public:
  static void declare(Contract& c) {
    c.doc(
        "The floor plane (a, b, c, d) in the camera frame, normal towards the camera (thesis §4.3.1). mode 'fit': "
        "RANSAC over the training source's frames — calibration frames of the bare floor — once, saved as the "
        "node's state and as floor_plane.yaml in its artifacts; 'given': the plane in `coefficients` (e.g. a "
        "floor_plane.yaml from an earlier fit); 'auto': for scans with unknown mounting, the floor is found in each "
        "frame — the largest plane whose normal is within max_tilt of the camera's up axis, the lowest along it "
        "when several are comparably large. The executor runs a fit pass for this node in every mode (it is "
        "trainable); in 'given' and 'auto' the pass learns nothing, so any source will do as fit_source.");
    c.input<Frame>("frame", "the frame (auto: searched for the floor; fit/given: only paces the output)");
    c.output<Plane>("plane", "the floor plane; invalid when auto mode found no floor in the frame");
    declare_timing_output(c);
    c.param_enum("mode", "fit", {"fit", "given", "auto"}, "where the plane comes from (see the node doc)");
    c.param_list("coefficients", Json::array(), "mode 'given': the plane [a, b, c, d], camera frame, metres");
    c.param_float("calibration_threshold", 0.05, "RANSAC inlier distance of the floor plane (Table 4.1, §4.3.1)")
        .unit("m")
        .min(1e-4);
    c.param_int("calibration_iterations", 500, "RANSAC hypotheses per plane (not in the thesis)").range(1, 100000);
    c.param_list("up", Json::array({0.0, -1.0, 0.0}),
                 "the camera's up axis in the camera frame (optical frame: x right, y down, z forward)");
    c.param_float("max_tilt", 0.785398,
                  "how far the floor normal may lean from `up` (45°: the camera may look down steeply)")
        .unit("rad")
        .range(0.0, 3.14159);
    c.param_int("seed", 42, "seed of the RANSAC generator").min(0);
    c.param_int("calibration_frames", 30,
                "mode 'fit': the first N frames of the training source calibrate the floor (the thesis calibrates "
                "on a few frames; a whole offline set of thousands would only cost memory)")
        .range(1, 100000);
    c.trainable();
  }

  void configure(const Params& p) override {
    mode_ = p.string("mode");
    search_.threshold = p.number("calibration_threshold");
    search_.iterations = int(p.integer("calibration_iterations"));
    search_.max_tilt = p.number("max_tilt");
    search_.seed = std::uint64_t(p.integer("seed"));
    calibration_frames_ = std::size_t(p.integer("calibration_frames"));
    const auto up = p.numbers("up");
    if (up.size() != 3 || !(Eigen::Vector3d(up[0], up[1], up[2]).norm() > 1e-9))
      throw config_error("up must be a non-zero vector [x, y, z]").node(p.node()).param("up");
    search_.up = Eigen::Vector3f(float(up[0]), float(up[1]), float(up[2])).normalized();
    const auto k = p.numbers("coefficients");
    if (mode_ == "given") {
      if (k.size() != 4)
        throw config_error("mode 'given' needs coefficients [a, b, c, d] (got " + std::to_string(k.size()) +
                           " numbers)")
            .node(p.node())
            .param("coefficients");
      plane_ = normalised(PlaneCoefficients(float(k[0]), float(k[1]), float(k[2]), float(k[3])), p.node());
      have_plane_ = true;
    } else if (!k.empty()) {
      throw config_error("coefficients are only read in mode 'given' (mode is '" + mode_ + "')")
          .node(p.node())
          .param("coefficients");
    }
    node_ = p.node();
  }

  // Only the first calibration_frames frames are kept, and the pass stops there (at once in
  // modes 'given' and 'auto', which learn nothing).
  void fit_start() override { calibration_.clear(); }
  bool fit_sample(const TrainingSample& s) override {
    if (mode_ != "fit") return false;
    if (s.inputs.get<Frame>("frame").cloud) calibration_.push_back(s);
    return calibration_.size() < calibration_frames_;
  }
  void fit_finish() override {
    if (mode_ != "fit") return;
    const std::vector<TrainingSample> samples = std::move(calibration_);
    calibration_.clear();
    std::vector<const CloudView*> views;
    std::vector<CloudView> storage;
    storage.reserve(samples.size());
    for (const auto& s : samples) {
      storage.emplace_back(s.inputs.get<Frame>("frame"));
      views.push_back(&storage.back());
    }
    if (views.empty())
      throw data_error("mode 'fit' needs calibration frames, and the fit source gave none").node(node_);
    const FloorFound found = calibrate_floor(views, search_);
    if (!found.found)
      throw data_error("floor calibration failed: " + found.reason + " (" + std::to_string(views.size()) + " frames)")
          .node(node_);
    plane_ = found.plane;
    have_plane_ = true;
  }

  // The state is a small YAML document, the same as the floor_plane.yaml artifact.
  void save_state(std::ostream& os) const override { os << plane_yaml(); }
  void load_state(std::istream& is) override {
    std::stringstream ss;
    ss << is.rdbuf();
    const std::string text = ss.str();
    const auto open = text.find('['), close = text.find(']');
    PlaneCoefficients pl;
    std::istringstream nums(
        open == std::string::npos || close == std::string::npos ? "" : text.substr(open + 1, close - open - 1));
    bool ok = true;
    for (int i = 0; i < 4 && ok; ++i) {
      char comma = 0;
      ok = bool(nums >> pl[i]);
      if (ok && i < 3) ok = bool(nums >> comma) && comma == ',';
    }
    if (text.find("floor_plane: none") != std::string::npos) return;  // given/auto: nothing learnt
    if (!ok) throw data_error("corrupt floor calibration state: " + text.substr(0, 80)).node(node_);
    plane_ = pl;
    have_plane_ = true;
  }

  void process(ProcessContext& ctx) override {
    const StopWatch watch;
    const Frame& f = frame_input(ctx);
    log_.count_frame(ctx);
    Plane out;
    if (mode_ == "auto") {
      const CloudView view(f);
      const FloorFound found = find_floor_in_frame(view, search_);
      out = to_plane(found.plane, found.found);
      if (!found.found) log_.add(ctx, "no floor found in the frame: " + found.reason);
    } else {
      if (!have_plane_)
        throw internal_error("the floor is not calibrated: its fit did not run (mode 'fit')")
            .node(ctx.node())
            .sample(ctx.sample().id);
      out = to_plane(plane_, true);
    }
    ctx.out<Plane>("plane", out);
    watch.emit(ctx);
  }

  void reset() override { log_.clear(); }
  void add_to_report(const SampleInfo& sample, const Json& share) override { log_.absorb(sample, share); }
  Json report() override {
    Json r = log_.report();
    r["mode"] = mode_;
    if (have_plane_) r["plane"] = {plane_[0], plane_[1], plane_[2], plane_[3]};
    return r;
  }
  void write_artifacts(const std::string& dir) override {
    if (mode_ == "auto" || !have_plane_) return;
    std::ofstream(dir + "/floor_plane.yaml") << plane_yaml();
  }

 private:
  static PlaneCoefficients normalised(PlaneCoefficients pl, const std::string& node) {
    const float n = pl.head<3>().norm();
    if (!(n > 1e-6f) || !pl.allFinite())
      throw config_error("coefficients [a, b, c, d] need a non-zero normal (a, b, c)").node(node).param("coefficients");
    return orient_towards_camera(pl / n);
  }
  std::string plane_yaml() const {
    if (!have_plane_) return "floor_plane: none\n";
    std::ostringstream os;
    os.precision(9);
    os << "# floor plane a*x + b*y + c*z + d = 0, camera frame (x right, y down, z forward), metres\n"
       << "floor_plane: [" << plane_[0] << ", " << plane_[1] << ", " << plane_[2] << ", " << plane_[3] << "]\n";
    return os.str();
  }

  std::string mode_, node_;
  FloorSearch search_;
  std::size_t calibration_frames_ = 30;
  std::vector<TrainingSample> calibration_;  // between fit_start() and fit_finish()
  PlaneCoefficients plane_ = PlaneCoefficients(0, -1, 0, 0);
  bool have_plane_ = false;
  WarningLog log_;
};

}  // namespace

void register_calibrate_floor(Registry& r) { r.node<CalibrateFloor>("segmentation.calibrate_floor"); }

}  // namespace homesight::seg
