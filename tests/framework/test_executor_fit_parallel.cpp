// The fit_finish() calls of a wave's nodes run side by side (up to the run's threads), yet every
// state, report and cache entry is that of fitting them one after another.
#include <filesystem>

#include "executor_helpers.h"

using namespace homesight;
using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

// One wave of five trainable nodes (a, b, c, mean, stream), then d on a's output.
const char* kPipeline = R"(
pipeline: fit_parallel
sources:
  train: {type: test.counter, params: {count: 20}}
  test: {type: test.counter, params: {count: 5, offset: 100}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  a: {type: test.fit_probe, inputs: {x: scaled.y}, params: {weight: 1}}
  b: {type: test.fit_probe, inputs: {x: scaled.y}, params: {weight: 2}}
  c: {type: test.fit_probe, inputs: {x: scaled.y}, params: {weight: 3}}
  mean: {type: test.mean_model, inputs: {x: scaled.y}}
  stream: {type: test.streaming_mean, inputs: {x: scaled.y}}
  d: {type: test.fit_probe, inputs: {x: a.y}, params: {weight: 4}}
  collect: {type: test.collect, inputs: {x: d.y}}
  collect_c: {type: test.collect, inputs: {x: c.y}}
)";

const char* kTrainable[] = {"a", "b", "c", "mean", "stream", "d"};

RunSummary run_in(const TempDir& tmp, const std::string& name, int threads, const std::vector<std::string>& sets = {},
                  const std::string& cache = "cache") {
  LoadOptions load;
  load.sets = sets;
  RunOptions o = quiet_options(tmp / name, tmp / cache, threads);
  return run(pipeline(kPipeline, load), test_registry(), o);
}

// results.json without what depends on the schedule: timings and whether the probes met.
Json comparable(Json results) {
  results.erase("timing");
  for (auto& entry : results["nodes"].items())
    if (entry.value().is_object()) entry.value().erase("met");
  return results;
}

}  // namespace

TEST_CASE("a wave's fits run side by side and give the states of fitting them one by one") {
  TempDir tmp("homesight-exec-fit-parallel");
  const RunSummary one = run_in(tmp, "one", 1, {}, "cache-one");
  // The first two fits of the wave start together on two threads: each waits for the other.
  const RunSummary two = run_in(tmp, "two", 2, {"a.meet=2", "b.meet=2"}, "cache-two");
  CHECK(two.results["nodes"]["a"]["met"] == true);
  CHECK(two.results["nodes"]["b"]["met"] == true);
  CHECK(one.results["nodes"]["a"]["met"] == false);
  CHECK(comparable(one.results) == comparable(two.results));
  for (const char* node : kTrainable) {
    CAPTURE(node);
    const std::string state = std::string("/state/") + node + ".bin";
    CHECK(fs::exists(tmp / "one" + state));
    CHECK(read_file(tmp / "one" + state) == read_file(tmp / "two" + state));
    CHECK(profile_row(tmp / "two", node)["state"] == "fit");
  }
  // The learnt values are those of the training samples 0, 2, ..., 38 in order.
  double sum = 0, norm = 0;
  for (int i = 0; i < 20; ++i) sum += (i + 1) * 2.0 * i, norm += i + 1;
  CHECK(two.results["nodes"]["b"]["value"].get<double>() == doctest::Approx(2 * sum / norm));
  CHECK(two.results["nodes"]["stream"]["in_order"] == true);
  CHECK(two.results["nodes"]["collect"]["count"] == 5);

  // The cache written by the side-by-side fits is the sequential one: a one-thread run loads
  // every state from it.
  const RunSummary again = run_in(tmp, "again", 1, {"a.meet=2", "b.meet=2"}, "cache-two");
  for (const char* node : kTrainable) CHECK(profile_row(tmp / "again", node)["state"] == "cache");
  for (const char* node : {"a", "b", "c", "d", "collect", "collect_c"}) {
    CAPTURE(node);
    CHECK(again.results["nodes"][node].value("value", Json()) == one.results["nodes"][node].value("value", Json()));
    CHECK(again.results["nodes"][node].value("sum", Json()) == one.results["nodes"][node].value("sum", Json()));
  }
}

TEST_CASE("a failing fit_finish names its node, and the wave's fits that ended are kept") {
  TempDir tmp("homesight-exec-fit-parallel-error");
  bool thrown = false;
  try {
    run_in(tmp, "failed", 2, {"b.fail_finish=true"});
  } catch (const Error& e) {
    thrown = true;
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.node() == "b");
  }
  CHECK(thrown);
  // a started before b: it was fitted and kept, in the run directory and the cache.
  CHECK(fs::exists(tmp / "failed/state/a.bin"));
  CHECK_FALSE(fs::exists(tmp / "failed/state/b.bin"));
  CHECK_FALSE(fs::exists(tmp / "failed/state/d.bin"));  // the next wave never ran
  const RunSummary fixed = run_in(tmp, "fixed", 2);
  CHECK(profile_row(tmp / "fixed", "a")["state"] == "cache");
  CHECK(profile_row(tmp / "fixed", "b")["state"] == "fit");
  CHECK(fixed.results["nodes"]["collect"]["count"] == 5);
}
