// pipelines/washington.yaml on the real Washington RGB-D views in ../shared/data/real (4 instances,
// leave-sequence-out: train on videos 1 and 4, test on video 2): every test view is one mask
// candidate, every path has its eval.recognition entry in results.json, and the best path
// recognises at least 90 % of the views with their instance alone (docs/washington.md).
#include <filesystem>

#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;
namespace fs = std::filesystem;

TEST_CASE("washington.yaml: mask candidates, knn per feature fused and the MLP; the best path >= 90 % strict recall") {
  const std::string real = test::real_data_dir();
  if (real.empty() || !fs::is_directory(real + "/washington")) {
    MESSAGE("real Washington RGB-D views (../shared/data/real/washington) not found; skipping");
    return;
  }
  test::TempDir tmp("homesight-washington");
  LoadOptions lo;
  lo.vars = {"data=" + real + "/washington"};
  const Graph g = load_graph(test::source_dir() + "/pipelines/washington.yaml", registry(), lo);
  RunOptions o;
  o.out_dir = tmp / "run";
  o.use_cache = false;
  o.timing_table = false;
  o.progress = false;
  o.on_error = int(OnError::Abort);
  o.threads = 2;
  const RunSummary s = run(g, registry(), o);
  CHECK(s.failed == 0);
  REQUIRE(s.samples > 0);
  const Json& nodes = s.results["nodes"];
  // Every test view gives its mask segment.
  CHECK(nodes["mask"]["segments"] == s.samples);
  CHECK(nodes["mask"]["too_few_points"] == 0);
  // The knn models: thresholds from physical neighbours, none all-zero (see the pipeline's comment).
  for (const char* knn : {"knn_sprh", "knn_opponent_color", "knn_transformed_rgb", "knn_hue_saturation"}) {
    CAPTURE(knn);
    CHECK(nodes[knn]["zero_threshold_models"] == 0);
    CHECK(!nodes[knn].contains("warning"));
  }

  double best = 0.0;
  for (const char* rec : {"rec_mlp", "rec_knn_mean", "rec_knn_majority", "rec_knn_sprh", "rec_knn_opponent_color",
                          "rec_knn_transformed_rgb", "rec_knn_hue_saturation"}) {
    CAPTURE(rec);
    REQUIRE(nodes.contains(rec));
    const Json& r = nodes[rec];
    CHECK(r["views"] == s.samples);
    CHECK(r["background"] == 0);
    for (const char* key : {"recall", "strict_recall", "ties", "unknown", "per_object", "confusion"})
      CHECK(r.contains(key));
    const double strict = r["strict_recall"].get<double>();
    MESSAGE(std::string(rec) << ": strict recall " << strict << ", recall " << r["recall"].get<double>());
    best = std::max(best, strict);
  }
  CHECK(best >= 0.9);
  // The network reaches it; the mean of the three knn answers (97 % here) moves with SPRH's seed,
  // one model per object (89-98 % over seeds 0-4), so it is held to 85 %.
  CHECK(nodes["rec_mlp"]["strict_recall"].get<double>() >= 0.9);
  CHECK(nodes["rec_knn_mean"]["strict_recall"].get<double>() >= 0.85);
  CHECK(fs::exists(tmp / "run/results.json"));
}
