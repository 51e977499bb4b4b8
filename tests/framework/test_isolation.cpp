// Fault isolation (docs/reliability.md): a node that throws, makes a NaN feature, segfaults, aborts,
// or hangs costs its sample only (running out of memory: test_resource_bounds.cpp). The crashing cases run the CLI with
// `--isolate` (the worker process dies, the supervisor skips the sample and starts a new one);
// the test plugin's test.misbehave node misbehaves on purpose on one sample.
#include <map>
#include <set>
#include <string>

#include "executor_helpers.h"
#include "homesight/json.h"

using namespace homesight;

namespace {

// In a sanitizer build ASan would catch the plugin's segfault first and report it as an abort;
// the worker's own handler is what is under test.
const char* kLetSegfaultsThrough = "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:handle_segv=0\"";

// sample id → {node, message} from a run directory's errors.json.
std::map<std::string, std::pair<std::string, std::string>> errors_of(const std::string& run_dir) {
  std::map<std::string, std::pair<std::string, std::string>> out;
  for (const auto& e : test::read_json(run_dir + "/errors.json"))
    out[e["sample"].get<std::string>()] = {e["node"].get<std::string>(), e["message"].get<std::string>()};
  return out;
}

// The values test.collect saw, in order.
std::vector<double> collected(const std::string& run_dir, const std::string& node = "collect") {
  return test::read_json(run_dir + "/results.json")["nodes"][node]["values"].get<std::vector<double>>();
}

std::vector<double> counter_without(int count, const std::set<int>& missing) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i)
    if (!missing.count(i)) v.push_back(i);
  return v;
}

const char* kCrashing = R"(
pipeline: crashing
sources:
  test: {type: test.counter, params: {count: 12}}
nodes:
  slow: {type: test.slow, inputs: {x: source.value}, params: {ms: 2}}
  segv: {type: test.misbehave, inputs: {x: slow.y}, params: {sample: s0004, what: segfault}}
  abrt: {type: test.misbehave, inputs: {x: segv.y}, params: {sample: s0009, what: abort}}
  running: {type: test.running_sum, inputs: {x: abrt.y}}
  collect: {type: test.collect, inputs: {x: abrt.y}}
)";

}  // namespace

TEST_CASE("--isolate: a sample that segfaults or aborts in a plugin costs that sample; the run goes on") {
  for (const char* threads : {"1", "2"}) {
    CAPTURE(threads);
    test::TempDir tmp;
    test::write_file(tmp / "p.yaml", kCrashing);
    const auto r = test::run_cli(test::with_test_plugins({"run", tmp / "p.yaml", "--out", tmp / "run", "--cache",
                                                          tmp / "cache", "--isolate", "--threads", threads}),
                                 kLetSegfaultsThrough);
    CHECK_MESSAGE(r.exit_code == 3, r.err);  // some samples failed
    const auto errors = errors_of(tmp / "run");
    REQUIRE(errors.size() == 2);
    CHECK(errors.at("s0004").first == "segv");
    CHECK(errors.at("s0004").second.find("crashed the worker process (SIGSEGV)") != std::string::npos);
    CHECK(errors.at("s0009").first == "abrt");
    CHECK(errors.at("s0009").second.find("SIGABRT") != std::string::npos);
    CHECK(collected(tmp / "run") == counter_without(12, {4, 9}));
    const Json results = test::read_json(tmp / "run/results.json");
    CHECK(results["samples"] == 12);
    CHECK(results["failed"] == 2);
    // The restarted workers took the samples before the crash from the cache.
    CHECK(test::cache_hits(tmp / "run", "slow") > 0);
    CHECK(r.err.find("sample 's0004' in node 'segv' crashed the worker process (SIGSEGV)") != std::string::npos);
  }
}

TEST_CASE("--isolate: a crash while fitting costs that training sample; the model is fitted without it") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", R"(
pipeline: fit_crash
settings: {fit_source: train, run_source: test}
sources:
  train: {type: test.counter, params: {count: 6}}
  test: {type: test.counter, params: {count: 3}}
nodes:
  segv: {type: test.misbehave, inputs: {x: source.value}, params: {sample: s0005, what: segfault}}
  model: {type: test.mean_model, inputs: {x: segv.y}}
)");
  const auto r = test::run_cli(
      test::with_test_plugins({"run", tmp / "p.yaml", "--out", tmp / "run", "--cache", tmp / "cache", "--isolate"}),
      kLetSegfaultsThrough);
  CHECK_MESSAGE(r.exit_code == 3, r.err);
  const Json results = test::read_json(tmp / "run/results.json");
  CHECK(results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(2.0));  // mean of 0..4, not 0..5
  const Json errors = test::read_json(tmp / "run/errors.json");
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]["phase"].get<std::string>().rfind("fit", 0) == 0);
  CHECK(errors[0]["sample"] == "s0005");
  // The same pipeline unsupervised and without the crash has another model (mean 2.5): the state
  // fitted without the skipped sample is cached under its own key.
  const auto clean = test::run_cli(test::with_test_plugins(
      {"run", tmp / "p.yaml", "--out", tmp / "clean", "--cache", tmp / "cache", "--set", "segv.sample=none"}));
  CHECK_MESSAGE(clean.exit_code == 0, clean.err);
  CHECK(test::read_json(tmp / "clean/results.json")["nodes"]["model"]["mean"].get<double>() == doctest::Approx(2.5));
}

TEST_CASE("--sample-timeout: a sample that hangs is stopped and skipped; the others finish") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", R"(
pipeline: hanging
sources:
  test: {type: test.counter, params: {count: 6}}
nodes:
  hang: {type: test.misbehave, inputs: {x: source.value}, params: {sample: s0002, what: hang, seconds: 120}}
  collect: {type: test.collect, inputs: {x: hang.y}}
)");
  const auto r = test::run_cli(test::with_test_plugins({"run", tmp / "p.yaml", "--out", tmp / "run", "--cache",
                                                        tmp / "cache", "--sample-timeout", "0.5", "--threads", "2"}));
  CHECK_MESSAGE(r.exit_code == 3, r.err);
  const auto errors = errors_of(tmp / "run");
  REQUIRE(errors.size() == 1);
  CHECK(errors.at("s0002").first == "hang");
  CHECK(errors.at("s0002").second.find("took longer than --sample-timeout 0.5 s") != std::string::npos);
  CHECK(collected(tmp / "run") == counter_without(6, {2}));
}

TEST_CASE("bad options of run: --sample-timeout, --max-memory") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", kCrashing);
  for (const auto& bad : std::vector<std::vector<std::string>>{{"--sample-timeout", "soon"},
                                                               {"--sample-timeout", "-1"},
                                                               {"--max-memory", "lots"},
                                                               {"--max-memory", "2T"}}) {
    const auto r =
        test::run_cli(test::with_test_plugins({"run", tmp / "p.yaml", "--out", tmp / "run", bad[0], bad[1]}));
    CHECK(r.exit_code == 2);
    CHECK_MESSAGE(r.err.find(bad[0]) != std::string::npos, r.err);
  }
}

TEST_CASE("a NaN in a node's histogram fails its sample at that node, naming the port and bin") {
  test::TempDir tmp;
  const Graph g = test::pipeline(R"(
pipeline: nan
sources:
  test: {type: test.counter, params: {count: 5}}
nodes:
  nan: {type: test.misbehave, inputs: {x: source.value}, params: {sample: s0003, what: nan}}
  after: {type: test.collect, inputs: {x: nan.y}}
)");
  const RunSummary s = run(g, test::test_registry(), test::quiet_options(tmp / "run", tmp / "cache"));
  CHECK(s.failed == 1);
  const auto errors = errors_of(tmp / "run");
  REQUIRE(errors.size() == 1);
  CHECK(errors.at("s0003").first == "nan");
  CHECK(errors.at("s0003").second == "output 'h' has a non-finite value (nan) at index 1");
  CHECK(collected(tmp / "run", "after") == counter_without(5, {3}));
}
