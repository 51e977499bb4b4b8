// The segmentation pipelines, end to end through load_graph + homesight::run and the CLI:
// segment_scan.yaml on a real scan, segmentation_eval.yaml on a few simulated scenes.
#include <filesystem>
#include <fstream>

#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;
namespace fs = std::filesystem;

namespace {

RunOptions quiet(const std::string& out) {
  RunOptions o;
  o.out_dir = out;
  o.use_cache = false;
  o.timing_table = false;
  o.on_error = int(OnError::Abort);
  return o;
}

std::string pipeline(const std::string& name) { return test::source_dir() + "/pipelines/" + name; }

}  // namespace

TEST_CASE("segment_scan.yaml: label PNGs, pictures and candidates of a real scan") {
  const std::string real = test::real_data_dir();
  if (real.empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  test::TempDir tmp("homesight-segment-scan");
  LoadOptions lo;
  // The office chair and the cabinet of this scan survive rejection (the milk-carton scan's
  // objects are smaller than the 100-voxel minimum, so it would give no candidates).
  lo.vars = {"input=" + real + "/pcl/region_growing_rgb_tutorial.pcd"};
  const Graph g = load_graph(pipeline("segment_scan.yaml"), registry(), lo);
  RunOptions o = quiet(tmp / "run");
  o.taps = {"geometric.segments"};
  const RunSummary s = run(g, registry(), o);
  CHECK(s.failed == 0);
  CHECK(s.samples == 1);
  CHECK(fs::file_size(tmp / "run/labels/region_growing_rgb_tutorial.png") > 100);
  CHECK(fs::file_size(tmp / "run/pictures/region_growing_rgb_tutorial.png") > 100);
  const Json& geo = s.results["nodes"]["geometric"];
  CHECK(geo["frames"] == 1);
  CHECK(s.results["nodes"]["floor"]["mode"] == "auto");
  // The tap: one JSON line per candidate, each with its points.
  std::ifstream tap(tmp / "run/taps/geometric.segments.jsonl");
  REQUIRE(tap.good());
  int candidates = 0;
  for (std::string line; std::getline(tap, line); ++candidates) {
    const Json row = Json::parse(line);
    CHECK(row["sample"] == "region_growing_rgb_tutorial");
    CHECK(row["item"] == candidates);
    CHECK(row["value"]["points"].get<int>() > 100);
  }
  CHECK(candidates >= 2);
}

TEST_CASE("segment_scan.yaml needs --var input, and says so") {
  CHECK_THROWS_WITH_AS(load_graph(pipeline("segment_scan.yaml"), registry()), doctest::Contains("input"), ConfigErrors);
}

TEST_CASE("segmentation_eval.yaml on simulated scenes: Table 4.2's keys for every method") {
  test::TempDir tmp("homesight-segmentation-eval");
  const auto sim = test::run_cli({"simulate", "--preset", "segmentation", "--frames", "2", "--out", tmp / "data"});
  REQUIRE_MESSAGE(sim.exit_code == 0, sim.err);
  LoadOptions lo;
  lo.vars = {"data=" + (tmp / "data")};
  const Graph g = load_graph(pipeline("segmentation_eval.yaml"), registry(), lo);
  const RunSummary s = run(g, registry(), quiet(tmp / "run"));
  CHECK(s.failed == 0);
  CHECK(s.samples == 2);
  for (const char* method : {"eval_geometric", "eval_pcl_stock", "eval_pcl_organized", "eval_chain"}) {
    INFO(std::string(method));
    const Json& r = s.results["nodes"][method];
    REQUIRE(r.is_object());
    for (const char* measure : {"precision", "recall"})
      for (const char* cls : {"floor", "wall", "object"}) {
        CHECK(r[measure].contains(cls));
        CHECK(r["in_range"][measure].contains(cls));
      }
    CHECK(r["ms_per_frame"]["mean"].get<double>() > 0.0);
    CHECK(r["ms_per_frame"]["p95"].get<double>() > 0.0);
    CHECK(fs::exists(tmp / (std::string("run/artifacts/") + method + "/segmentation.csv")));
  }
  // The chain and the composite agree (same labels, so the same table).
  const Json& a = s.results["nodes"]["eval_geometric"];
  const Json& b = s.results["nodes"]["eval_chain"];
  CHECK(a["precision"] == b["precision"]);
  CHECK(a["recall"] == b["recall"]);
  CHECK(b["ms_per_frame"]["nodes"].size() == 8);
  // Figure 4-5 pictures.
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(tmp / "run/artifacts/pictures")) pngs += e.path().extension() == ".png";
  CHECK(pngs == 2);
  // The calibration was fitted once and written.
  CHECK(fs::exists(tmp / "run/artifacts/floor/floor_plane.yaml"));
}

TEST_CASE("the CLI runs segment_scan.yaml") {
  const std::string real = test::real_data_dir();
  if (real.empty()) return;
  test::TempDir tmp("homesight-segment-scan-cli");
  const auto r = test::run_cli({"run", pipeline("segment_scan.yaml"), "--var",
                                "input=" + real + "/pcl/region_growing_rgb_tutorial.pcd", "--out", tmp / "run"});
  CHECK_MESSAGE(r.exit_code == 0, r.err);
  CHECK(fs::exists(tmp / "run/labels/region_growing_rgb_tutorial.png"));
  CHECK(fs::exists(tmp / "run/results.json"));
}
