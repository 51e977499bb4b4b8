// Frames per second of the simulated Kinect (target: >= 20 VGA frames/s on one core, so rendering
// keeps up with a pipeline; BENCHMARKS.md, "Simulator"):
// the full sensor model (ray cast, shading, noise, dropout, colour) for each preset, on one
// thread and on two (parallel samples, as `homesight simulate --threads 2` renders them).
//
//   build-bench/bin/bench_simulator --benchmark_counters_tabular=true
//   build-bench/bin/bench_simulator --benchmark_filter=BM_Full   # full scale, CPU time per frame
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

// The full-scale presets as the thesis reproduction renders them (offline: 52 objects, one view
// per viewing angle, 312 frames; online 150; segmentation 70), one thread, every 11th sample in
// turn. Measured in thread CPU time (no UseRealTime): other builds on the machine barely move it.
void BM_Full(benchmark::State& state, const std::string& preset) {
  static std::map<std::string, std::unique_ptr<Simulation>> sims;
  auto& sim = sims[preset];
  if (!sim) {
    SimConfig c;
    c.preset = preset;
    c.scale = "full";
    c.seed = 1;
    if (preset == "offline") c.objects = 52, c.per_angle = 1;
    sim = std::make_unique<Simulation>(c);
  }
  homesight::Frame f;
  std::size_t i = 0;
  for (auto _ : state) {
    sim->render(i % sim->size(), f);
    benchmark::DoNotOptimize(f.cloud.get());
    i += 11;  // coprime with every preset's size: all samples, in a spread order
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Full, offline, "offline")->Unit(benchmark::kMillisecond)->MinTime(6.0);
BENCHMARK_CAPTURE(BM_Full, online, "online")->Unit(benchmark::kMillisecond)->MinTime(4.0);
BENCHMARK_CAPTURE(BM_Full, segmentation, "segmentation")->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_Offline)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK(BM_Online)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK(BM_Segmentation)->Unit(benchmark::kMillisecond)->UseRealTime()->Threads(1)->Threads(2);
BENCHMARK(BM_RayCastOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
