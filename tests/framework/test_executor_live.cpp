// What `homesight ros` asks of the executor: a run source whose samples arrive during the run
// (RunOptions::live_next), observed outputs handed over in sample order (observe / on_sample),
// and trained state from files (state_dir) instead of the cache or a fit.
#include <filesystem>
#include <mutex>

#include "../fixtures/plugins/test_types.h"
#include "executor_helpers.h"

using namespace homesight;
using namespace homesight::test;

namespace {

const char* kPipeline = R"(
pipeline: live
sources:
  train: {type: test.counter, params: {count: 10}}
  test: {type: test.counter, params: {count: 5, offset: 100}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  model: {type: test.mean_model, inputs: {x: scaled.y}}
  collect: {type: test.collect, inputs: {x: model.y}}
)";

// A live run of `n` samples arriving one by one; what on_sample saw, in order.
struct Observed {
  std::mutex mutex;
  std::vector<std::string> ids;
  std::vector<double> values;
};

RunSummary live_run(const TempDir& tmp, const std::string& name, std::size_t n, int threads, Observed& seen) {
  RunOptions o = quiet_options(tmp / name, tmp / "cache", threads);
  o.live_next = [n](std::size_t i, SampleInfo& s) {
    if (i >= n) return false;
    s.id = "live" + std::to_string(i);
    return true;
  };
  o.observe = {"model.y"};
  o.on_sample = [&seen](const SampleInfo& s, const std::vector<Value>& v, bool failed) {
    std::lock_guard<std::mutex> lock(seen.mutex);
    REQUIRE(v.size() == 1);
    CHECK(!failed);
    seen.ids.push_back(s.id);
    seen.values.push_back(v[0].get<testing::Number>().v);
  };
  return run(pipeline(kPipeline), test_registry(), o);
}

}  // namespace

TEST_CASE("a live run streams the samples live_next hands over, and on_sample sees them in order") {
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    TempDir tmp("homesight-exec-live");
    Observed seen;
    const RunSummary s = live_run(tmp, "live", 7, threads, seen);
    CHECK(s.samples == 7);
    CHECK(s.failed == 0);
    CHECK(!s.interrupted);
    // The model was fitted on train (mean of 0..9 scaled by 2 = 9); the live samples are the
    // run source's process() on indices 0..6 (offset 100), scaled by 2, minus 9.
    REQUIRE(seen.values.size() == 7);
    for (std::size_t i = 0; i < 7; ++i) {
      CHECK(seen.ids[i] == "live" + std::to_string(i));
      CHECK(seen.values[i] == doctest::Approx(2.0 * (100 + double(i)) - 9.0));
    }
    CHECK(calls(tmp / "live", "test") == 7);
    // A live frame is never seen twice: the run phase writes no cache entries for it, so a
    // second live run computes everything again.
    Observed again;
    live_run(tmp, "again", 3, threads, again);
    CHECK(cache_hits(tmp / "again", "scaled") == 0);
    CHECK(calls(tmp / "again", "scaled") == 3);
  }
}

TEST_CASE("a live run needs a fit source other than its run source") {
  TempDir tmp("homesight-exec-live-same");
  RunOptions o = quiet_options(tmp / "out", tmp / "cache");
  o.live_next = [](std::size_t, SampleInfo&) { return false; };
  std::string yaml = kPipeline;
  yaml += "settings: {fit_source: test, run_source: test}\n";
  CHECK_THROWS_WITH(run(pipeline(yaml), test_registry(), o), doctest::Contains("fit source other than its run source"));
}

TEST_CASE("state_dir: trained state from a run directory's files, without reading the fit source") {
  TempDir tmp("homesight-exec-state-dir");
  run(pipeline(kPipeline), test_registry(), quiet_options(tmp / "first", tmp / "cache"));
  for (const std::string& dir : {tmp / "first", tmp / "first/state"}) {
    CAPTURE(dir);
    RunOptions o = quiet_options(tmp / "second", "");
    o.use_cache = false;
    o.state_dir = dir;
    const RunSummary s = run(pipeline(kPipeline), test_registry(), o);
    CHECK(s.results["nodes"]["model"]["fits"] == 0);
    CHECK(s.results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(9.0));
    CHECK(calls(tmp / "second", "train") == 0);
    CHECK(profile_row(tmp / "second", "model")["state"] == "state_dir");
  }
  RunOptions o = quiet_options(tmp / "third", "");
  o.use_cache = false;
  o.state_dir = tmp / "nowhere";
  try {
    run(pipeline(kPipeline), test_registry(), o);
    FAIL("a missing state file must be a config error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(e.node() == "model");
    CHECK(std::string(e.what()).find("nowhere/model.bin") != std::string::npos);
  }
}
