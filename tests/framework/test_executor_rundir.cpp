// Every run leaves a run directory: resolved config, plugins, results, profile, errors, state and
// node artifacts — each a complete file that parses.
#include <filesystem>
#include <fstream>

#include "../fixtures/plugins/test_types.h"
#include "executor_helpers.h"
#include "homesight/runtime/plugin_loader.h"

using namespace homesight;
using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

// Writes one artifact per sample through the context, and a summary at the end.
class ArtifactWriter : public Node {
 public:
  static void declare(Contract& c) { c.input<testing::Number>("x", "input"); }
  void process(ProcessContext& ctx) override {
    std::ofstream(ctx.artifact_dir() + "/" + ctx.sample().id + ".txt") << ctx.in<testing::Number>("x").v;
  }
  void write_artifacts(const std::string& dir) override { std::ofstream(dir + "/summary.txt") << "done"; }
};

const char* kPipeline = R"(
pipeline: rundir
sources:
  train: {type: test.counter, params: {count: 4}}
  test: {type: test.counter, params: {count: 3}}
nodes:
  model: {type: test.mean_model, inputs: {x: source.value}}
  failer: {type: test.fail_on, inputs: {x: model.y}, params: {sample: s0001}}
  writer: {type: local.artifacts, inputs: {x: failer.y}}
  collect: {type: test.collect, inputs: {x: model.y}}
)";

}  // namespace

TEST_CASE("the run directory holds every file, complete and parseable") {
  TempDir tmp("homesight-exec-rundir");
  Registry registry;
  PluginRecord rec = load_plugin_file(registry, test_plugin("testnodes"));
  REQUIRE(rec.loaded);
  registry.node<ArtifactWriter>("local.artifacts");
  const Graph g = pipeline(kPipeline, {}, &registry);

  const std::string out = tmp / "runs/nested/run";  // parents are created
  RunOptions o = quiet_options(out, tmp / "cache", 2);
  o.plugins = {rec};
  const RunSummary s = run(g, registry, o);
  CHECK(s.out_dir == out);

  CHECK(read_file(out + "/config.resolved.yaml") == g.resolved_yaml);
  CHECK(read_file(out + "/config.resolved.yaml").find("test.mean_model") != std::string::npos);

  const Json plugins = read_json(out + "/plugins.json");
  REQUIRE(plugins.size() == 1);
  CHECK(plugins[0]["name"] == "testnodes");
  CHECK(plugins[0]["version"] == "1.0.0");
  CHECK(plugins[0]["file"] == rec.file);
  CHECK(plugins[0]["loaded"] == true);

  const Json results = read_json(out + "/results.json");
  CHECK(results["pipeline"] == "rundir");
  CHECK(results["samples"] == 3);
  CHECK(results["failed"] == 1);
  CHECK(results["interrupted"] == false);
  CHECK(results["nodes"]["model"]["mean"].get<double>() == doctest::Approx(1.5));
  CHECK(results["nodes"]["collect"]["count"] == 3);
  CHECK_FALSE(results["nodes"].contains("writer"));  // a null report is left out
  CHECK(results == s.results);

  // Profile: one row per node in graph order, the used sources first.
  const Json profile = read_json(out + "/profile.json");
  std::vector<std::string> names;
  for (const auto& row : profile) names.push_back(row["node"]);
  CHECK(names == std::vector<std::string>{"train", "test", "model", "failer", "writer", "collect"});
  for (const auto& row : profile)
    for (const char* key : {"type", "calls", "cache_hits", "total_ms", "mean_ms", "p95_ms"}) CHECK(row.contains(key));
  CHECK(profile[0]["source"] == true);
  CHECK(profile[2]["type"] == "test.mean_model");
  CHECK(profile[4]["calls"] == 2);
  REQUIRE(s.profile.size() == 6);
  CHECK(s.profile[4].node == "writer");
  CHECK(s.profile[4].calls == 2);

  const Json errors = read_json(out + "/errors.json");
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]["node"] == "failer");

  CHECK(fs::file_size(out + "/state/model.bin") == sizeof(double));
  CHECK(read_file(out + "/artifacts/writer/summary.txt") == "done");
  CHECK(fs::exists(out + "/artifacts/writer/s0000.txt"));
  CHECK(fs::exists(out + "/artifacts/writer/s0002.txt"));
  CHECK_FALSE(fs::exists(out + "/artifacts/writer/s0001.txt"));  // failed upstream
  CHECK_FALSE(fs::exists(out + "/artifacts/collect"));           // nothing written: no empty directory

  // No temp files are left behind.
  for (const auto& e : fs::recursive_directory_iterator(out))
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("profile timings are consistent: total = mean * calls, p95 within the total") {
  TempDir tmp("homesight-exec-profile");
  RunOptions o = quiet_options(tmp / "run", tmp / "cache");
  o.use_cache = false;
  const RunSummary s = run(pipeline(R"(
pipeline: profile
sources:
  test: {type: test.counter, params: {count: 50}}
nodes:
  spun: {type: test.spin, inputs: {x: source.value}, params: {iterations: 20000}}
  collect: {type: test.collect, inputs: {x: spun.y}}
)"),
                           test_registry(), o);
  const NodeProfile& spun = s.profile[1];
  CHECK(spun.node == "spun");
  CHECK(spun.calls == 50);
  CHECK(spun.total_ms > 0.0);
  CHECK(spun.mean_ms == doctest::Approx(spun.total_ms / 50));
  CHECK(spun.p95_ms > 0.0);
  CHECK(spun.p95_ms <= spun.total_ms);
}

TEST_CASE("results.json times the phases and each run sample's nodes") {
  TempDir tmp("homesight-exec-timing");
  const std::string yaml = R"(
pipeline: timing
sources:
  test: {type: test.counter, params: {count: 7}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  collect: {type: test.collect, inputs: {x: scaled.y}}
)";
  RunOptions o = quiet_options(tmp / "run", tmp / "cache", 2);
  o.use_cache = false;
  const RunSummary s = run(pipeline(yaml), test_registry(), o);
  const Json t = read_json(tmp / "run/results.json")["timing"];
  CHECK(t["threads"] == 2);
  CHECK(t["run_ms"].get<double>() >= 0);
  CHECK(t["fit_ms"].get<double>() >= 0);
  CHECK(t["samples_per_s"].get<double>() > 0);
  const Json& per = t["sample_ms"];
  CHECK(per["median"].get<double>() >= 0);
  CHECK(per["p95"].get<double>() >= per["median"].get<double>());
  CHECK(per["mean"].get<double>() >= 0);
  CHECK(s.results["timing"] == t);
}

// A file of the run directory that cannot be written (here: a directory stands in its place,
// which no rename can replace) must not cost the others.
TEST_CASE("a run file that cannot be written costs only itself: results.json lists it, or INTERRUPTED says why") {
  TempDir tmp("homesight-exec-rundir-fail");
  const Graph g = pipeline(R"(
pipeline: rundir_fail
sources:
  train: {type: test.counter, params: {count: 4}}
  test: {type: test.counter, params: {count: 3}}
nodes:
  model: {type: test.mean_model, inputs: {x: source.value}}
  failer: {type: test.fail_on, inputs: {x: model.y}, params: {sample: s0001}}
  collect: {type: test.collect, inputs: {x: failer.y}}
)");
  for (const char* blocked : {"profile.json", "errors.json"}) {
    CAPTURE(blocked);
    const std::string out = tmp / (std::string("run-") + blocked);
    fs::create_directories(out + "/" + blocked + "/keep");
    Error error = internal_error("none");
    try {
      run(g, test_registry(), quiet_options(out, tmp / "cache"));
      FAIL("the run did not report the failed write");
    } catch (const Error& e) {
      error = e;
    }
    CHECK(error.message().find(out + "/" + blocked) != std::string::npos);
    // Everything else is there, results.json last and naming what failed.
    const Json results = read_json(out + "/results.json");
    REQUIRE(results["write_errors"].size() == 1);
    CHECK(results["write_errors"][0].get<std::string>().find(blocked) != std::string::npos);
    CHECK(results["samples"] == 3);
    for (const char* other : {"profile.json", "errors.json"})
      if (std::string(other) != blocked) CHECK(read_json(out + "/" + other).is_array());
    CHECK_FALSE(fs::exists(out + "/INTERRUPTED"));
  }

  // Without results.json the directory says the run did not complete, and why.
  const std::string out = tmp / "run-results";
  fs::create_directories(out + "/results.json/keep");
  CHECK_THROWS_AS(run(g, test_registry(), quiet_options(out, tmp / "cache")), Error);
  const std::string marker = read_file(out + "/INTERRUPTED");
  CHECK(marker.rfind("interrupted: ", 0) == 0);
  CHECK(marker.find(out + "/results.json") != std::string::npos);
  CHECK(read_json(out + "/errors.json").size() == 1);  // s0001 failed, and errors.json says so
  CHECK(read_json(out + "/profile.json").is_array());

  // A later run that succeeds removes the marker.
  fs::remove_all(out + "/results.json");
  run(g, test_registry(), quiet_options(out, tmp / "cache"));
  CHECK_FALSE(fs::exists(out + "/INTERRUPTED"));
  CHECK(read_json(out + "/results.json")["samples"] == 3);
}
