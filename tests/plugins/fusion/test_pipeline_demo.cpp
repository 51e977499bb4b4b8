// pipelines/demo.yaml (scripts/demo.sh) end to end on a smaller training set: simulator ->
// segmentation -> three features -> three knn -> majority -> sectors -> recognition measures and
// the semantic map, then `homesight report` on the run directory.
#include <filesystem>

#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

TEST_CASE("demo.yaml: trains the three classifiers in one pass, tours the home, writes the map and the report") {
  test::TempDir tmp("homesight-demo");
  const Registry& reg = test::plugin_registry();
  LoadOptions lo;
  lo.vars = {"objects=8", "per_angle=6"};  // 288 training views instead of 2,160
  const Graph g = load_graph(test::source_dir() + "/pipelines/demo.yaml", reg, lo);
  RunOptions o;
  o.out_dir = tmp / "run";
  o.cache_dir = tmp / "cache";
  o.threads = 2;
  o.timing_table = false;
  o.progress = false;
  o.on_error = int(OnError::Abort);
  const RunSummary s = run(g, reg, o);
  CHECK(s.samples == 40);
  CHECK(s.failed == 0);
  const Json& n = s.results["nodes"];
  for (const char* knn : {"knn_sprh", "knn_opponent_color", "knn_transformed_rgb"}) {
    CAPTURE(knn);
    CHECK(n[knn]["metric"] == "squared_chord");
    CHECK(n[knn]["examples"].get<int>() > 200);
    CHECK(n[knn]["models"].get<int>() >= 8);
  }
  CHECK(n["knn_sprh"]["layout"] == Json::array({5, 5, 5, 5}));
  CHECK(n["knn_opponent_color"]["layout"] == Json::array({16, 16}));
  CHECK(n["knn_transformed_rgb"]["layout"] == Json::array({3, 32}));  // three channels of 32 bins
  // The floor's fit pass stopped after its calibration frames, and the three classifiers shared
  // one pass: the 288 training views were read once for them, not three times.
  const Json profile = Json::parse(test::read_file(tmp / "run/profile.json"));
  for (const auto& row : profile)
    if (row["node"] == "train") CHECK(row["calls"].get<int>() < 288 + 60);
  const Json& rec = n["recognition"];
  CHECK(rec["views"].get<int>() > 20);
  for (const char* k : {"recall", "ties", "unknown"}) {
    CAPTURE(k);
    CHECK(rec[k].get<double>() >= 0.0);
    CHECK(rec[k].get<double>() <= 1.0);
  }
  CHECK(rec["map_objects"].get<int>() > 0);
  CHECK(fs::file_size(tmp / "run/artifacts/map/semantic_map.svg") > 1000);
  CHECK(fs::file_size(tmp / "run/artifacts/map/semantic_map.json") > 100);
  const auto report = test::run_cli({"report", tmp / "run"});
  CHECK_MESSAGE(report.exit_code == 0, report.err);
  CHECK(fs::file_size(tmp / "run/report.html") > 10000);
}
