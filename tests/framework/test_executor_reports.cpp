// Node reports are part of the cached state: a node's per-sample report shares are stored with
// the cached outputs downstream of it and replayed when those are hits, in sample order; what a
// fit found is stored with the fitted state. So a warm run reports what a cold run reports.
#include <filesystem>

#include "../fixtures/plugins/test_types.h"
#include "executor_helpers.h"
#include "homesight/runtime/plugin_loader.h"

using namespace homesight;
using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

// Not cacheable itself; lists the samples it was told about, in the order it was told.
class Lister : public Node {
 public:
  static void declare(Contract& c) {
    c.input<testing::Number>("x", "input");
    c.output<testing::Number>("y", "x");
  }
  void process(ProcessContext& ctx) override {
    const double x = ctx.in<testing::Number>("x").v;
    ctx.report() = {{"sample", ctx.sample().id}, {"x", x}};
    ctx.out("y", testing::Number{x});
  }
  void reset() override { seen_ = Json::array(); }
  void add_to_report(const SampleInfo& s, const Json& share) override {
    CHECK(share["sample"] == s.id);
    seen_.push_back(share);
  }
  Json report() override { return {{"seen", seen_}}; }

 private:
  Json seen_ = Json::array();
};

// Trainable: counts its training samples, which its state does not hold.
class CountingModel : public BatchLearner {
 public:
  static void declare(Contract& c) {
    c.input<testing::Number>("x", "input");
    c.output<testing::Number>("y", "x");
    c.trainable();
  }
  void fit_all(std::vector<TrainingSample> samples) override { fitted_ = samples.size(); }
  void save_state(std::ostream& os) const override { os << "fitted"; }
  void load_state(std::istream&) override {}
  void process(ProcessContext& ctx) override { ctx.output("y", ctx.input("x")); }
  Json fit_report() const override { return {{"training_samples", fitted_}}; }
  Json report() override { return {{"kind", "counting"}, {"timing", {{"fit_ms", 1.5}}}}; }

 private:
  std::size_t fitted_ = 0;
};

// Adds to its share: counts the calls on each sample.
class Increment : public Node {
 public:
  static void declare(Contract& c) {
    c.input<testing::Number>("x", "input");
    c.output<testing::Number>("y", "x");
  }
  void process(ProcessContext& ctx) override {
    Json& share = ctx.report();
    const int before = share.is_object() ? share.value("calls", 0) : 0;
    share["calls"] = before + 1;
    ctx.output("y", ctx.input("x"));
  }
  void reset() override { calls_ = 0; }
  void add_to_report(const SampleInfo&, const Json& share) override { calls_ += share.value("calls", 0); }
  Json report() override { return {{"calls", calls_}}; }

 private:
  int calls_ = 0;
};

const char* kPipeline = R"(
pipeline: reports
sources:
  train: {type: test.counter, params: {count: 5}}
  test: {type: test.counter, params: {count: 12}}
nodes:
  lister: {type: local.lister, inputs: {x: source.value}}
  slow: {type: test.slow, inputs: {x: lister.y}, params: {ms: 0}}
  model: {type: local.counting, inputs: {x: slow.y}}
  collect: {type: test.collect, inputs: {x: model.y}}
)";

}  // namespace

TEST_CASE("a warm run replays the report shares of the nodes its cache hits skip, and the fit's report") {
  TempDir tmp("homesight-exec-reports");
  Registry registry;
  PluginRecord rec = load_plugin_file(registry, test_plugin("testnodes"));
  REQUIRE(rec.loaded);
  registry.node<Lister>("local.lister");
  registry.node<CountingModel>("local.counting");
  const Graph g = pipeline(kPipeline, {}, &registry);
  auto run_into = [&](const std::string& name, int threads) {
    RunOptions o = quiet_options(tmp / name, tmp / "cache", threads);
    o.plugins = {rec};
    return run(g, registry, o).results;
  };
  Json cold = run_into("cold", 2);
  CHECK(calls(tmp / "cold", "lister") == 5 + 12);
  const Json& seen = cold["nodes"]["lister"]["seen"];
  REQUIRE(seen.size() == 12);  // the run's samples only (every pass starts with reset)
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(seen[i]["x"] == double(i));  // in sample order
  CHECK(cold["nodes"]["model"]["training_samples"] == 5);
  CHECK(cold["nodes"]["model"]["kind"] == "counting");
  // Wall times leave the node's report for results.json's `timing`.
  CHECK_FALSE(cold["nodes"]["model"].contains("timing"));
  CHECK(cold["timing"]["nodes"]["model"]["fit_ms"] == 1.5);

  Json warm = run_into("warm", 2);
  CHECK(calls(tmp / "warm", "lister") == 0);  // slow's hits skipped it
  CHECK(calls(tmp / "warm", "slow") == 0);
  cold.erase("timing");
  warm.erase("timing");
  CHECK(warm.dump() == cold.dump());

  // One thread, half the cache gone: some samples hit, some run.
  std::vector<fs::path> entries;
  for (const auto& e : fs::recursive_directory_iterator(tmp / "cache"))
    if (e.path().extension() == ".bin" && e.path().parent_path().filename() != "state") entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  REQUIRE(entries.size() >= 12);
  for (std::size_t i = 0; i < entries.size(); i += 2) fs::remove(entries[i]);
  Json mixed = run_into("mixed", 1);
  CHECK(calls(tmp / "mixed", "lister") > 0);
  CHECK(calls(tmp / "mixed", "lister") < 17);
  mixed.erase("timing");
  CHECK(mixed.dump() == cold.dump());

  // Another pipeline naming its nodes otherwise hits the same entries: shares are matched by what
  // a node computes, not by its name.
  const std::string renamed = R"(
pipeline: renamed
sources:
  train: {type: test.counter, params: {count: 5}}
  test: {type: test.counter, params: {count: 12}}
nodes:
  names: {type: local.lister, inputs: {x: source.value}}
  wait: {type: test.slow, inputs: {x: names.y}, params: {ms: 0}}
  fitted: {type: local.counting, inputs: {x: wait.y}}
  gather: {type: test.collect, inputs: {x: fitted.y}}
)";
  const Graph other = pipeline(renamed, {}, &registry);
  RunOptions o = quiet_options(tmp / "renamed", tmp / "cache", 2);
  o.plugins = {rec};
  const Json r = run(other, registry, o).results;
  CHECK(calls(tmp / "renamed", "names") == 0);
  CHECK(r["nodes"]["names"] == cold["nodes"]["lister"]);
  CHECK(r["nodes"]["fitted"] == cold["nodes"]["model"]);
}

TEST_CASE("a node that runs after a hit replayed its share reports its own share, not both") {
  TempDir tmp("homesight-exec-reports");
  Registry registry;
  PluginRecord rec = load_plugin_file(registry, test_plugin("testnodes"));
  REQUIRE(rec.loaded);
  registry.node<Increment>("local.increment");
  // `slow` is cached; `direct` is not and reads `counter` too, after `slow`'s hit has replayed
  // counter's share from the entry.
  const Graph g = pipeline(R"(
pipeline: replay_then_run
sources:
  test: {type: test.counter, params: {count: 12}}
nodes:
  counter: {type: local.increment, inputs: {x: source.value}}
  slow: {type: test.slow, inputs: {x: counter.y}, params: {ms: 0}}
  collect: {type: test.collect, inputs: {x: slow.y}}
  direct: {type: test.scale, inputs: {x: counter.y}, cache: false}
  collect_direct: {type: test.collect, inputs: {x: direct.y}}
)",
                           {}, &registry);
  auto run_into = [&](const std::string& name) {
    RunOptions o = quiet_options(tmp / name, tmp / "cache", 1);
    o.plugins = {rec};
    return run(g, registry, o).results;
  };
  const Json cold = run_into("cold");
  CHECK(cold["nodes"]["counter"]["calls"] == 12);
  const Json warm = run_into("warm");
  CHECK(calls(tmp / "warm", "slow") == 0);
  CHECK(calls(tmp / "warm", "counter") == 12);  // run anyway, for `direct`
  CHECK(warm["nodes"]["counter"]["calls"] == 12);
}
