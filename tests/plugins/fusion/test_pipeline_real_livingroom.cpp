// pipelines/real_livingroom.yaml on the five real slambook views (../shared/data/real): the floor
// found in each frame, the map frame set on the floor, candidates associated across views.
// The positions below were read off this pipeline's map (docs/images are not needed: each one is
// the map object whose snapshot shows the armchair or a dining chair, checked by eye once); the
// test holds that each of these objects is one map object seen from several views.
#include <filesystem>

#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

struct Expected {
  const char* what;
  double x, y;  // map frame, metres (origin below the first camera, x along its view)
  int min_views;
};

}  // namespace

TEST_CASE("real_livingroom.yaml: the armchair and the chairs each become one map object seen from several views") {
  const std::string real = test::real_data_dir();
  if (real.empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  test::TempDir tmp("homesight-livingroom");
  const Registry& reg = test::plugin_registry();
  const Graph g = load_graph(test::source_dir() + "/pipelines/real_livingroom.yaml", reg);
  RunOptions o;
  o.out_dir = tmp / "run";
  o.use_cache = false;
  o.timing_table = false;
  o.progress = false;
  o.on_error = int(OnError::Abort);
  const RunSummary s = run(g, reg, o);
  CHECK(s.samples == 5);
  CHECK(s.failed == 0);
  const Json& nodes = s.results["nodes"];
  CHECK(nodes["level"]["aligned"] == 5);
  CHECK(nodes["level"]["reference_frame"] == "1");
  const Json& seq = nodes["views"]["by_sequence"]["joinMap"];
  const Json& objects = seq["objects"];
  // Association merges: fewer map objects than candidates over the five views.
  CHECK(objects.size() < seq["views"].get<std::size_t>());
  for (const Expected& e :
       {Expected{"the armchair", 4.46, 1.29, 3}, Expected{"the dining chair by the table end", 2.41, 0.41, 3},
        Expected{"the dining chair across the table", 3.87, 0.32, 3}}) {
    CAPTURE(e.what);
    int near = 0, views = 0;
    for (const auto& obj : objects) {
      const double dx = obj["position"][0].get<double>() - e.x, dy = obj["position"][1].get<double>() - e.y;
      if (std::hypot(dx, dy) < 0.35) {
        ++near;
        views = std::max(views, obj["views"].get<int>());
      }
    }
    CHECK(near == 1);  // one object there, not one per view
    CHECK(views >= e.min_views);
  }
  // The floor stands at z = 0: every object's centroid is above it and below the ceiling.
  for (const auto& obj : objects) {
    CHECK(obj["position"][2].get<double>() > 0.0);
    CHECK(obj["position"][2].get<double>() < 2.5);
  }
  CHECK(fs::file_size(tmp / "run/artifacts/map/semantic_map.png") > 1000);
  CHECK(fs::file_size(tmp / "run/artifacts/map/semantic_map.json") > 100);
}
