// pipelines/real_livingroom.yaml with its folder source replaced by ros.bag reading the same
// five views from a bag: the same semantic map (objects, positions, views per object).
#include "ros_test_util.h"
#include "test_support.h"

#ifndef HOMESIGHT_WITH_ROS
TEST_CASE("real_livingroom.yaml on a bag (skipped: built without ROS 1)") {
  MESSAGE("ROS 1 packages were not found at configure time; scripts/setup.sh installs them. Skipping the ROS tests.");
}
#else
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"

using namespace homesight;
using namespace rostest;

namespace {

RunSummary run_pipeline(const std::string& file, const std::string& out) {
  const Registry& reg = test::plugin_registry();
  const Graph g = load_graph(file, reg);
  RunOptions o;
  o.out_dir = out;
  o.use_cache = false;
  o.timing_table = false;
  o.progress = false;
  o.on_error = int(OnError::Abort);
  return run(g, reg, o);
}

}  // namespace

TEST_CASE("real_livingroom.yaml reading a bag of the views makes the folder's map") {
  if (joinmap().empty()) {
    MESSAGE("real data not found; skipping");
    return;
  }
  test::TempDir tmp("homesight-rosbag-livingroom");
  const std::string bag = tmp / "joinMap.bag";
  write_joinmap_bag(bag);

  // The same pipeline with the source swapped: everything after the source is untouched.
  write_livingroom_bag_pipeline(bag, tmp / "livingroom_bag.yaml");

  const RunSummary folder = run_pipeline(test::source_dir() + "/pipelines/real_livingroom.yaml", tmp / "folder");
  const RunSummary from_bag = run_pipeline(tmp / "livingroom_bag.yaml", tmp / "bag");
  CHECK(folder.samples == 5);
  CHECK(from_bag.samples == 5);
  CHECK(from_bag.failed == 0);
  const Json& a = folder.results["nodes"];
  const Json& b = from_bag.results["nodes"];
  CHECK(b["level"]["aligned"] == 5);
  CHECK(b["level"]["reference_frame"] == "1000.000000000");  // the first view, by its stamp
  const Json& fa = a["views"]["by_sequence"]["joinMap"];
  const Json& fb = b["views"]["by_sequence"]["joinMap"];
  CHECK(fa["views"] == fb["views"]);
  const Json& oa = fa["objects"];
  const Json& ob = fb["objects"];
  REQUIRE(oa.size() == ob.size());
  CHECK(oa.size() > 0);
  for (std::size_t i = 0; i < oa.size(); ++i) {
    CAPTURE(i);
    CHECK(oa[i]["views"] == ob[i]["views"]);
    for (int d = 0; d < 3; ++d)
      CHECK(oa[i]["position"][d].get<double>() == doctest::Approx(ob[i]["position"][d].get<double>()).epsilon(1e-9));
  }
}
#endif
