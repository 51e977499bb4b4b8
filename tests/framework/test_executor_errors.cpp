// Per-sample failure policy: under `skip` a failing sample is recorded and the rest complete;
// under `abort` the first error is rethrown, naming the node and sample. Ctrl-C (the stop flag)
// ends the run cleanly.
#include <filesystem>

#include "../fixtures/plugins/test_types.h"
#include "executor_helpers.h"
#include "homesight/runtime/plugin_loader.h"

using namespace homesight;
using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

std::string failing_pipeline(const std::string& policy) {
  return R"(
pipeline: failing
settings: {on_error: )" +
         policy + R"(}
sources:
  test: {type: test.counter, params: {count: 10}}
nodes:
  failer: {type: test.fail_on, inputs: {x: source.value}, params: {sample: s0003}}
  after: {type: test.scale, inputs: {x: failer.y}, params: {factor: 1}, cache: false}
  collect: {type: test.collect, inputs: {x: after.y}}
  beside: {type: test.collect, inputs: {x: source.value}}
)";
}

// Throws a plain std::exception (not a homesight::Error) on odd samples.
class OddThrower : public Node {
 public:
  static void declare(Contract& c) {
    c.input<testing::Number>("x", "input");
    c.output<testing::Number>("y", "x");
  }
  void process(ProcessContext& ctx) override {
    if (ctx.sample().index % 2) throw std::out_of_range("odd sample");
    ctx.output("y", ctx.input("x"));
  }
};

}  // namespace

TEST_CASE("on_error: skip records the failing sample and completes the others") {
  TempDir tmp("homesight-exec-skip");
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    const std::string out = tmp / ("run" + std::to_string(threads));
    RunOptions o = quiet_options(out, tmp / "cache", threads);
    const RunSummary s = run(pipeline(failing_pipeline("skip")), test_registry(), o);
    CHECK(s.samples == 10);
    CHECK(s.failed == 1);
    CHECK(s.exit_code() == 3);
    // Downstream of the failure nothing is called for that sample; an independent branch is.
    CHECK(calls(out, "failer") == 10);
    CHECK(calls(out, "after") == 9);
    CHECK(s.results["nodes"]["collect"]["count"] == 9);
    CHECK(s.results["nodes"]["beside"]["count"] == 10);
    CHECK(s.results["failed"] == 1);

    const Json errors = read_json(out + "/errors.json");
    REQUIRE(errors.size() == 1);
    CHECK(errors[0]["sample"] == "s0003");
    CHECK(errors[0]["index"] == 3);
    CHECK(errors[0]["node"] == "failer");
    CHECK(errors[0]["category"] == "data");
    CHECK(errors[0]["message"].get<std::string>().find("fails on purpose") != std::string::npos);
  }
}

TEST_CASE("on_error: abort rethrows the first error with node and sample, after writing the run") {
  TempDir tmp("homesight-exec-abort");
  RunOptions o = quiet_options(tmp / "run", tmp / "cache");
  bool thrown = false;
  try {
    run(pipeline(failing_pipeline("abort")), test_registry(), o);
  } catch (const Error& e) {
    thrown = true;
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.node() == "failer");
    CHECK(e.sample() == "s0003");
  }
  CHECK(thrown);
  const Json results = read_json(tmp / "run/results.json");
  CHECK(results["nodes"]["beside"]["count"].get<int>() >= 3);
  CHECK(results["nodes"]["beside"]["count"].get<int>() < 10);
  CHECK(read_json(tmp / "run/errors.json").size() == 1);
  CHECK(fs::exists(tmp / "run/profile.json"));
}

TEST_CASE("RunOptions.on_error overrides the pipeline's setting") {
  TempDir tmp("homesight-exec-override");
  RunOptions skip = quiet_options(tmp / "skip", tmp / "cache");
  skip.on_error = static_cast<int>(OnError::Skip);
  CHECK(run(pipeline(failing_pipeline("abort")), test_registry(), skip).exit_code() == 3);

  RunOptions abort = quiet_options(tmp / "abort", tmp / "cache", 2);
  abort.on_error = static_cast<int>(OnError::Abort);
  CHECK_THROWS_AS(run(pipeline(failing_pipeline("skip")), test_registry(), abort), Error);
}

TEST_CASE("the stop flag ends the run cleanly and says so") {
  TempDir tmp("homesight-exec-stop");
  std::atomic<bool> stop{true};
  RunOptions o = quiet_options(tmp / "run", tmp / "cache", 2);
  o.stop = &stop;
  const RunSummary s = run(pipeline(failing_pipeline("skip")), test_registry(), o);
  CHECK(s.interrupted);
  CHECK(s.samples == 0);
  CHECK(s.exit_code() == 1);
  CHECK(read_json(tmp / "run/results.json")["interrupted"] == true);
}

TEST_CASE("problems that stop the whole run are Errors naming what is wrong") {
  TempDir tmp("homesight-exec-whole");
  // The run source is not among the pipeline's sources.
  Graph g = pipeline(failing_pipeline("skip"));
  g.settings.run_source = "nowhere";
  RunOptions o = quiet_options(tmp / "run", tmp / "cache");
  CHECK_THROWS_WITH_AS(run(g, test_registry(), o), doctest::Contains("nowhere"), Error);
}

TEST_CASE("a std::exception from a node is recorded as an internal error of that node") {
  TempDir tmp("homesight-exec-std");
  Registry registry;
  REQUIRE(load_plugin_file(registry, test_plugin("testnodes")).loaded);
  registry.node<OddThrower>("local.odd_thrower");
  const Graph g = pipeline(R"(
pipeline: odd
sources:
  test: {type: test.counter, params: {count: 6}}
nodes:
  odd: {type: local.odd_thrower, inputs: {x: source.value}}
  collect: {type: test.collect, inputs: {x: odd.y}}
)",
                           {}, &registry);
  RunOptions o = quiet_options(tmp / "run", tmp / "cache", 2);
  const RunSummary s = run(g, registry, o);
  CHECK(s.failed == 3);
  CHECK(s.results["nodes"]["collect"]["sum"].get<double>() == doctest::Approx(0.0 + 2.0 + 4.0));
  const Json errors = read_json(tmp / "run/errors.json");
  REQUIRE(errors.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(errors[i]["index"] == 2 * i + 1);  // in sample order, whatever the threads
    CHECK(errors[i]["node"] == "odd");
    CHECK(errors[i]["category"] == "internal");
    CHECK(errors[i]["message"] == "odd sample");
  }
}
