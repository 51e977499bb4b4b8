// Framework overhead, against these targets (BENCHMARKS.md, "Framework"):
//   * per node call <= 5 us: a chain of 10 test.noop nodes over 100,000 samples, cache off;
//   * --threads 2 >= 1.8x the throughput of --threads 1 on a CPU-bound pipeline (test.spin).
// Plus the cost of answering a sample from the cache.
//
//   build/bin/bench_framework --benchmark_counters_tabular=true
//
// Every iteration is a whole homesight::run (enumerate, stream, write the run directory).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <string>

#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "homesight/runtime/plugin_loader.h"

namespace fs = std::filesystem;
using namespace homesight;

namespace {

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    const std::string file = std::string(HOMESIGHT_TEST_PLUGIN_DIR) + "/libhomesight_test_testnodes.so";
    PluginRecord rec = load_plugin_file(*reg, file);
    if (!rec.loaded) throw std::runtime_error("cannot load the test plugin " + file + ": " + rec.reason);
    return reg;
  }();
  return *r;
}

// A scratch directory for run directories and the cache, removed at exit.
const std::string& scratch() {
  static struct Scratch {
    std::string path;
    Scratch() {
      path = (fs::temp_directory_path() / ("homesight-bench-" + std::to_string(std::random_device{}()))).string();
      fs::create_directories(path);
    }
    ~Scratch() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  } s;
  return s.path;
}

RunOptions options(int threads, bool cache) {
  RunOptions o;
  o.out_dir = scratch() + "/run";
  o.cache_dir = scratch() + "/cache";
  o.use_cache = cache;
  o.threads = threads;
  o.timing_table = false;
  return o;
}

std::string noop_chain(long long samples, int length) {
  std::string y =
      "pipeline: noop_chain\nsources:\n  test: {type: test.counter, params: {count: " + std::to_string(samples) +
      "}}\nnodes:\n";
  std::string from = "source.value";
  for (int i = 1; i <= length; ++i) {
    const std::string name = "n" + std::to_string(i);
    y += "  " + name + ": {type: test.noop, inputs: {x: " + from + "}}\n";
    from = name + ".y";
  }
  return y;
}

// Seconds per node call: 10 noop calls per sample (the source's call is counted as overhead too).
void BM_NodeCallOverhead(benchmark::State& state) {
  const long long samples = state.range(0);
  constexpr int kChain = 10;
  const Graph g = load_graph_text(noop_chain(samples, kChain), "noop_chain.yaml", registry());
  const RunOptions o = options(1, false);
  for (auto _ : state) {
    RunSummary s = run(g, registry(), o);
    benchmark::DoNotOptimize(s.samples);
  }
  state.counters["per_node_call"] = benchmark::Counter(
      double(samples * kChain), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["samples/s"] = benchmark::Counter(double(samples), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_NodeCallOverhead)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// CPU-bound: each sample spins ~0.5 ms in one node. Compare samples/s of threads 1 and 2.
void BM_SpinThroughput(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const Graph g = load_graph_text(R"(
pipeline: spin
sources:
  test: {type: test.counter, params: {count: 400}}
nodes:
  spun: {type: test.spin, inputs: {x: source.value}, params: {iterations: 200000}}
  collect: {type: test.collect, inputs: {x: spun.y}}
)",
                                  "spin.yaml", registry());
  const RunOptions o = options(threads, false);
  for (auto _ : state) {
    RunSummary s = run(g, registry(), o);
    benchmark::DoNotOptimize(s.samples);
  }
  state.counters["samples/s"] = benchmark::Counter(400.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SpinThroughput)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// A fully cached re-run: each sample is one cache-file read of one node.
void BM_CachedRerun(benchmark::State& state) {
  const long long samples = state.range(0);
  const Graph g = load_graph_text(
      "pipeline: cached\nsources:\n  test: {type: test.counter, params: {count: " + std::to_string(samples) +
          "}}\nnodes:\n  added: {type: test.add, inputs: {a: source.value}, params: "
          "{offset: 1}}\n",
      "cached.yaml", registry());
  const RunOptions o = options(1, true);
  run(g, registry(), o);  // fill the cache
  for (auto _ : state) {
    RunSummary s = run(g, registry(), o);
    benchmark::DoNotOptimize(s.samples);
  }
  state.counters["per_cache_hit"] =
      benchmark::Counter(double(samples), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CachedRerun)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
