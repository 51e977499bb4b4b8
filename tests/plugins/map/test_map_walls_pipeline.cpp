// map.walls in a pipeline: the simulator's online tour (small scale) segmented as
// pipelines/demo.yaml does, then map.walls; the simulator's class and instance images say which
// candidates are pieces of wall, clutter (cupboards, doors) or objects. And on the real slambook
// living room (pipelines/real_livingroom.yaml's chain), when ../shared/data/real is there.
#include <array>
#include <map>

#include "algorithms/ground_truth.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "test_support.h"

using namespace homesight;

namespace {

// What a candidate shows, from all its pixels: an object (an instance covers half of them, as
// the multi-view recall counts it), else the most common class.
enum Kind { kObject, kWall, kOther, kRest, kKinds };

Kind kind_of(const Frame& f, const Segment& s) {
  if (fusion::truth_object(f, s, 0.5) >= 0) return kObject;
  std::array<std::size_t, 5> classes{};
  for (int i : s.indices) ++classes[std::min<std::size_t>(f.class_labels[std::size_t(i)], 4)];
  const auto best = std::max_element(classes.begin(), classes.end()) - classes.begin();
  return best == int(PixelClass::Wall) ? kWall : best == int(PixelClass::Other) ? kOther : kRest;
}

// Counts the kept and dropped candidates by what they show (the test's own ground truth).
class TruthKinds : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("test: candidates kept and dropped by their ground-truth kind");
    c.ordered();
    c.input<Frame>("frame", "frame with class and instance images");
    c.input<Segments>("kept", "candidates kept");
    c.input<Segments>("dropped", "candidates dropped");
  }
  void process(ProcessContext& ctx) override {
    const Frame& f = ctx.in<Frame>("frame");
    for (const Segment& s : ctx.in<Segments>("kept")) ++counts_[kind_of(f, s)][0];
    for (const Segment& s : ctx.in<Segments>("dropped")) ++counts_[kind_of(f, s)][1];
  }
  void reset() override { counts_ = {}; }
  Json report() override {
    Json j = Json::object();
    const char* names[kKinds] = {"object", "wall", "other", "rest"};
    for (int k = 0; k < kKinds; ++k) j[names[k]] = {{"kept", counts_[k][0]}, {"dropped", counts_[k][1]}};
    return j;
  }

 private:
  std::array<std::array<std::size_t, 2>, kKinds> counts_{};
};

// The largest candidate dropped, and the large ones (furniture) kept.
class Sizes : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("test: sizes of the candidates kept and dropped");
    c.ordered();
    c.input<Segments>("kept", "candidates kept");
    c.input<Segments>("dropped", "candidates dropped");
  }
  void process(ProcessContext& ctx) override {
    for (const Segment& s : ctx.in<Segments>("kept")) large_kept_ += s.point_count() >= 5000;
    for (const Segment& s : ctx.in<Segments>("dropped")) largest_dropped_ = std::max(largest_dropped_, s.point_count());
  }
  void reset() override { large_kept_ = largest_dropped_ = 0; }
  Json report() override { return Json{{"large_kept", large_kept_}, {"largest_dropped", largest_dropped_}}; }

 private:
  std::size_t large_kept_ = 0, largest_dropped_ = 0;
};

Registry& registry() {
  static Registry& r = []() -> Registry& {
    Registry& reg = test::plugin_registry();
    reg.node<TruthKinds>("test.truth_kinds");
    reg.node<Sizes>("test.sizes");
    return reg;
  }();
  return r;
}

RunSummary run_yaml(const test::TempDir& tmp, const std::string& yaml, int threads) {
  const std::string file = tmp / "pipeline.yaml";
  test::write_file(file, yaml);
  const Graph g = load_graph(file, registry());
  RunOptions o;
  o.out_dir = tmp / ("run-t" + std::to_string(threads));
  o.use_cache = false;
  o.timing_table = false;
  o.progress = false;
  o.threads = threads;
  o.on_error = int(OnError::Abort);
  return run(g, registry(), o);
}

double share(const Json& j, const char* kind) {
  const double kept = j[kind]["kept"].get<double>(), dropped = j[kind]["dropped"].get<double>();
  return kept + dropped > 0 ? dropped / (kept + dropped) : 0.0;
}

}  // namespace

TEST_CASE("map.walls on the simulated tour: pieces of wall and clutter dropped, objects kept") {
  test::TempDir tmp("homesight-walls");
  // pipelines/demo.yaml's floor and segmentation on its test source, then map.walls.
  const std::string yaml =
      "pipeline: walls_sim\n"
      "sources:\n"
      "  test: {type: io.simulator, params: {preset: online, scale: small, seed: 1}}\n"
      "settings: {fit_source: test}\n"
      "nodes:\n"
      "  floor: {type: segmentation.calibrate_floor, params: {mode: fit}, inputs: {frame: source.frame}}\n"
      "  segment:\n"
      "    type: segmentation.geometric\n"
      "    params: {max_distance: 4.5, border_margin: 0.0, max_voxels: 100000}\n"
      "    inputs: {frame: source.frame, plane: floor.plane}\n"
      "  walls: {type: map.walls, inputs: {frame: source.frame, segments: segment.segments, plane: floor.plane}}\n"
      "  truth: {type: test.truth_kinds, inputs: {frame: source.frame, kept: walls.segments, dropped: "
      "walls.dropped}}\n";
  const RunSummary s = run_yaml(tmp, yaml, 2);
  REQUIRE(s.samples == 40);
  REQUIRE(s.failed == 0);
  const Json& truth = s.results["nodes"]["truth"];
  const Json& walls = s.results["nodes"]["walls"];
  MESSAGE("ground truth: " << truth.dump());
  MESSAGE("map.walls: " << walls["truth"].dump());
  // Measured (seed 1): objects 78 kept, 0 dropped; wall pieces 4 kept, 75 dropped; clutter 16
  // dropped.
  CHECK(truth["object"]["kept"].get<int>() > 50);
  CHECK(share(truth, "object") <= 0.02);
  CHECK(truth["wall"]["dropped"].get<int>() > 50);
  CHECK(share(truth, "wall") >= 0.85);
  CHECK(share(truth, "other") >= 0.7);
  // The node's own counts (from a subsample of each candidate) agree on the objects.
  CHECK(walls["truth"]["object"]["dropped"] == truth["object"]["dropped"]);
  CHECK(walls["candidates"].get<int>() == walls["dropped"].get<int>() + truth["object"]["kept"].get<int>() +
                                              truth["wall"]["kept"].get<int>() + truth["other"]["kept"].get<int>() +
                                              truth["rest"]["kept"].get<int>());
  // The room's walls (6.5 x 5.5 m, the tour sees three of them) lie on its sides. (A 1.3 m run at
  // the edge of the floor seen, by the left wall's end, is taken too; no candidate lies on it.)
  const Json& found = walls["by_map"]["online_s1"]["walls"];
  CHECK(found.size() >= 3);
  for (const Json& w : found) {
    if (w["length"].get<double>() < 1.45) continue;
    const double ax = w["a"][0], ay = w["a"][1], bx = w["b"][0], by = w["b"][1];
    const bool side =
        (std::abs(ax) < 0.15 && std::abs(bx) < 0.15) || (std::abs(ax - 6.5) < 0.15 && std::abs(bx - 6.5) < 0.15) ||
        (std::abs(ay) < 0.15 && std::abs(by) < 0.15) || (std::abs(ay - 5.5) < 0.15 && std::abs(by - 5.5) < 0.15);
    CHECK_MESSAGE(side, w.dump());
  }
}

TEST_CASE("map.walls on the real living room: the chairs, the armchair and the sofa stay") {
  const std::string real = test::real_data_dir();
  if (real.empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  test::TempDir tmp("homesight-walls-real");
  // pipelines/real_livingroom.yaml's chain (raw slambook poses: the floor plane stands the map up).
  const std::string yaml =
      "pipeline: walls_real\n"
      "sources:\n"
      "  test: {type: io.rgbd, params: {path: \"" +
      real +
      "/slambook/ch5/joinMap\", layout: slambook, fx: 518.0, "
      "fy: 519.0, cx: 325.5, cy: 253.5}}\n"
      "settings: {fit_source: test, run_source: test}\n"
      "nodes:\n"
      "  floor: {type: segmentation.calibrate_floor, params: {mode: auto}, inputs: {frame: source.frame}}\n"
      "  segment:\n"
      "    type: segmentation.geometric\n"
      "    params: {max_distance: 4.0, border_margin: 0.0, max_voxels: 100000}\n"
      "    inputs: {frame: source.frame, plane: floor.plane}\n"
      "  walls: {type: map.walls, inputs: {frame: source.frame, segments: segment.segments, plane: floor.plane}}\n"
      "  sizes: {type: test.sizes, inputs: {kept: walls.segments, dropped: walls.dropped}}\n";
  const RunSummary s = run_yaml(tmp, yaml, 1);
  REQUIRE(s.failed == 0);
  const Json& walls = s.results["nodes"]["walls"];
  MESSAGE("map.walls: " << walls["by_map"].dump());
  // Measured: 36 candidates, 3 dropped (874-2,452 points: a strip of the curtain at the top right
  // of view 4 and the fireplace surround at the left image border in views 4 and 5), two walls
  // (2.5 and 1.5 m) found; the 16 candidates of 5,000 points or more (the furniture) all stay.
  const Json& sizes = s.results["nodes"]["sizes"];
  MESSAGE("sizes: " << sizes.dump());
  CHECK(walls["candidates"] == 36);
  CHECK(walls["dropped"].get<int>() <= 4);
  CHECK(sizes["largest_dropped"].get<int>() < 5000);
  CHECK(sizes["large_kept"].get<int>() >= 12);
  CHECK(walls["by_map"]["joinMap"]["walls"].size() >= 1);
}
