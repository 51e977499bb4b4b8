// Frames per second of the simulated Kinect (target: >= 20 VGA frames/s on one core, so rendering
// keeps up with a pipeline; BENCHMARKS.md, "Simulator"):
// the full sensor model (ray cast, shading, noise, dropout, colour) for each preset, on one
// thread and on two (parallel samples, as `homesight simulate --threads 2` renders them).
//
//   build-sim/bench/bench_simulator --benchmark_counters_tabular=true
//
// The renderer is internal to the io plugin: this links its homesight_io_internals library.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <mutex>

#include "algorithms/simulator/presets.h"
#include "algorithms/simulator/scene.h"

using namespace homesight::io::sim;

namespace {

const Simulation& simulation(const std::string& preset) {
  static std::map<std::string, std::unique_ptr<Simulation>> sims;
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  auto& s = sims[preset];
  if (!s) {
    SimConfig c;
    c.preset = preset;
    c.seed = 1;
    s = std::make_unique<Simulation>(c);
  }
  return *s;
}

// Render the preset's samples in turn (each thread its own), scene building included.
void render(benchmark::State& state, const std::string& preset) {
  const Simulation& sim = simulation(preset);
  homesight::Frame f;
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 7;
  for (auto _ : state) {
    sim.render(i % sim.size(), f);
    benchmark::DoNotOptimize(f.cloud.get());
    i += 3;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Offline(benchmark::State& s) { render(s, "offline"); }
void BM_Online(benchmark::State& s) { render(s, "online"); }
void BM_Segmentation(benchmark::State& s) { render(s, "segmentation"); }

// The ray cast alone (no sensor model), for the segmentation scenes.
void BM_RayCastOnly(benchmark::State& state) {
  const Simulation& sim = simulation("segmentation");
  std::vector<float> z;
  std::vector<int> prim;
  std::size_t i = 0;
  for (auto _ : state) {
    const SamplePlan plan = sim.plan(i++ % sim.size());
    const auto scene = sim.scene(plan);
    cast_depth(*scene, sim.camera(plan), homesight::Intrinsics{}, z, prim);
    benchmark::DoNotOptimize(z.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_Offline)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK(BM_Online)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK(BM_Segmentation)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK(BM_RayCastOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
