// The executor runs samples in parallel, yet `ordered` nodes see them in sample order, and
// every report, tap and count is the same for any thread count.
#include <chrono>
#include <thread>

#include "../fixtures/plugins/test_types.h"
#include "executor_helpers.h"
#include "homesight/runtime/plugin_loader.h"

using namespace homesight;
using namespace homesight::test;

namespace {

const char* kPipeline = R"(
pipeline: threads
sources:
  test: {type: test.counter, params: {count: 60}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  spun: {type: test.spin, inputs: {x: scaled.y}, params: {iterations: 3000}}
  running: {type: test.running_sum, inputs: {x: spun.y}}
  collect: {type: test.collect, inputs: {x: running.y}}
  direct: {type: test.collect, inputs: {x: scaled.y}}
)";

struct Outcome {
  RunSummary summary;
  Json results;
  std::string tap_running, tap_scaled;
  std::vector<long long> calls;
};

Outcome run_with(const Graph& g, int threads, const TempDir& tmp) {
  const std::string out = tmp / ("run-t" + std::to_string(threads));
  RunOptions o = quiet_options(out, tmp / "cache", threads);
  o.use_cache = false;
  o.taps = {"running.y", "scaled.y"};
  Outcome r;
  r.summary = run(g, test_registry(), o);
  r.results = read_json(out + "/results.json");
  r.tap_running = read_file(out + "/taps/running.y.jsonl");
  r.tap_scaled = read_file(out + "/taps/scaled.y.jsonl");
  for (const char* n : {"test", "scaled", "spun", "running", "collect", "direct"}) r.calls.push_back(calls(out, n));
  return r;
}

// Forwards x after a delay that shrinks along each group of 4 samples, so later samples overtake
// earlier ones on other threads: only the ordered gate keeps the running sum right.
class Stagger : public Node {
 public:
  static void declare(Contract& c) {
    c.input<testing::Number>("x", "input");
    c.output<testing::Number>("y", "x, late");
  }
  void process(ProcessContext& ctx) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(2 * (3 - ctx.sample().index % 4)));
    ctx.output("y", ctx.input("x"));
  }
};

}  // namespace

TEST_CASE("an ordered node sees samples in order even when later samples arrive first") {
  TempDir tmp("homesight-exec-threads-stagger");
  Registry registry;
  REQUIRE(load_plugin_file(registry, test_plugin("testnodes")).loaded);
  registry.node<Stagger>("local.stagger");
  const Graph g = pipeline(R"(
pipeline: stagger
sources:
  test: {type: test.counter, params: {count: 24}}
nodes:
  late: {type: local.stagger, inputs: {x: source.value}}
  running: {type: test.running_sum, inputs: {x: late.y}}
  collect: {type: test.collect, inputs: {x: running.y}}
)",
                           {}, &registry);
  for (int threads : {1, 4}) {
    CAPTURE(threads);
    RunOptions o = quiet_options(tmp / ("run" + std::to_string(threads)), tmp / "cache", threads);
    o.use_cache = false;
    const RunSummary s = run(g, registry, o);
    const Json& values = s.results["nodes"]["collect"]["values"];
    REQUIRE(values.size() == 24);
    for (int k = 0; k < 24; ++k) CHECK(values[k].get<double>() == doctest::Approx(k * (k + 1) / 2.0));
  }
}

TEST_CASE("results, taps and call counts are identical for 1 and 2 threads") {
  TempDir tmp("homesight-exec-threads");
  const Graph g = pipeline(kPipeline);
  const Outcome one = run_with(g, 1, tmp);
  const Outcome two = run_with(g, 2, tmp);
  const Outcome three = run_with(g, 3, tmp);

  CHECK(one.summary.samples == 60);
  CHECK(two.summary.samples == 60);
  CHECK(one.summary.exit_code() == 0);
  CHECK(one.results["nodes"] == two.results["nodes"]);
  CHECK(one.results["nodes"] == three.results["nodes"]);
  CHECK(one.tap_running == two.tap_running);
  CHECK(one.tap_running == three.tap_running);
  CHECK(one.tap_scaled == two.tap_scaled);
  CHECK(one.calls == two.calls);
  CHECK(one.calls == std::vector<long long>(6, 60));

  // The running sum is right only if it saw the samples in order: sum of 2*i for i <= k.
  const Json& values = two.results["nodes"]["collect"]["values"];
  REQUIRE(values.size() == 60);
  for (int k = 0; k < 60; ++k) CHECK(values[k].get<double>() == doctest::Approx(double(k) * (k + 1)).epsilon(1e-2));
}

TEST_CASE("an ordered node downstream of a failing sample does not stall the other threads") {
  TempDir tmp("homesight-exec-threads-fail");
  const Graph g = pipeline(R"(
pipeline: ordered_fail
sources:
  test: {type: test.counter, params: {count: 30}}
nodes:
  spun: {type: test.spin, inputs: {x: source.value}, params: {iterations: 2000}}
  failer: {type: test.fail_on, inputs: {x: spun.y}, params: {sample: s0007}}
  running: {type: test.running_sum, inputs: {x: failer.y}}
  collect: {type: test.collect, inputs: {x: running.y}}
)");
  Json reference;
  for (int threads : {1, 2, 4}) {
    CAPTURE(threads);
    const std::string out = tmp / ("run" + std::to_string(threads));
    RunOptions o = quiet_options(out, tmp / "cache", threads);
    o.use_cache = false;
    RunSummary s = run(g, test_registry(), o);
    CHECK(s.failed == 1);
    CHECK(calls(out, "running") == 29);
    Json nodes = read_json(out + "/results.json")["nodes"];
    CHECK(nodes["collect"]["count"] == 29);
    if (reference.is_null()) reference = nodes;
    CHECK(nodes == reference);
  }
  // The sum skips sample 7: the last value is sum(0..29) - 7.
  CHECK(reference["collect"]["values"].back().get<double>() == doctest::Approx(435.0 - 7.0).epsilon(1e-2));
}

TEST_CASE("threads default to the pipeline's settings.threads") {
  TempDir tmp("homesight-exec-threads-setting");
  const Graph g = pipeline(R"(
pipeline: setting
settings: {threads: 2}
sources:
  test: {type: test.counter, params: {count: 12}}
nodes:
  running: {type: test.running_sum, inputs: {x: source.value}}
  collect: {type: test.collect, inputs: {x: running.y}}
)");
  CHECK(g.settings.threads == 2);
  RunOptions o = quiet_options(tmp / "run", tmp / "cache", 0);
  RunSummary s = run(g, test_registry(), o);
  CHECK(s.samples == 12);
  CHECK(s.results["nodes"]["collect"]["sum"].get<double>() == doctest::Approx(286.0));  // sum of k(k+1)/2
}
