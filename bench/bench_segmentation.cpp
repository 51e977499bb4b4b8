// Segmentation speed (BENCHMARKS.md, "Segmentation"): segmentation.geometric against the
// stock-PCL baselines on the same VGA frames — simulated segmentation scenes and the real Kinect
// scans — one thread.
// Targets: geometric median ≤ 8 ms per frame, ≥ 20× faster than pcl_stock and ≥ 5× faster than
// pcl_organized, all in the same run.
//
//   build/bin/bench_segmentation                  # Google Benchmark timings, then the comparison
//   build/bin/bench_segmentation --benchmark_filter=none   # the comparison only
// Environment: HOMESIGHT_BENCH_SCENES (simulated scenes, default 10), HOMESIGHT_BENCH_REPEATS
// (timings per frame and method in the comparison, default 5), HOMESIGHT_BENCH_METHODS (a
// comma-separated subset of the three methods for the comparison, e.g. to profile one; the
// speed-ups and targets need all three), HOMESIGHT_MALLOC=default (glibc's allocator policy, not
// the one `homesight run` sets).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <pcl/io/pcd_io.h>
#include <string>
#include <vector>

#include "homesight/harness.h"
#include "homesight/runtime/allocator.h"
#include "homesight/runtime/plugin_loader.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/segment.h"

using namespace homesight;

namespace {

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    for (const auto& rec : load_plugins(*reg, {HOMESIGHT_PLUGIN_DIR}))
      if (!rec.loaded) std::cerr << "bench_segmentation: plugin not loaded: " << rec.reason << "\n";
    return reg;
  }();
  return *r;
}

struct BenchFrame {
  std::string name;
  Value frame, plane;
};

int env_int(const char* name, int def) {
  const char* v = std::getenv(name);
  return v ? std::max(1, std::atoi(v)) : def;
}

Value auto_floor(const Value& frame) {
  NodeHarness h(registry(), "segmentation.calibrate_floor", "mode: auto");
  h.input("frame", frame);
  return h.process().get("plane");
}

// Simulated segmentation scenes (io.simulator, the simulator's fixed mounting: 1.0 m, 15° down)
// and the real scans (auto floor).
const std::vector<BenchFrame>& frames() {
  static const std::vector<BenchFrame> all = [] {
    std::vector<BenchFrame> out;
    const int scenes = env_int("HOMESIGHT_BENCH_SCENES", 10);
    NodeHarness sim(registry(), "io.simulator",
                    "preset: segmentation\nscale: small\nframes: " + std::to_string(scenes));
    auto& source = dynamic_cast<SourceNode&>(sim.node());
    Plane mount;
    mount.coefficients = Eigen::Vector4f(0.f, -0.9659258f, -0.2588190f, 1.0f);
    mount.valid = true;
    for (const SampleInfo& info : source.enumerate()) {
      sim.sample(info);
      out.push_back({"sim/" + info.id, sim.process().get("frame"), Value::make(mount)});
    }
    const std::string real = std::string(HOMESIGHT_SOURCE_DIR) + "/../shared/data/real/pcl/";
    for (const char* name : {"milk_cartoon_all_small_clorox", "region_growing_rgb_tutorial"}) {
      auto cloud = pcl::make_shared<Frame::Cloud>();
      if (!std::filesystem::exists(real + name + ".pcd") || pcl::io::loadPCDFile(real + name + ".pcd", *cloud) != 0)
        continue;
      Frame f;
      f.cloud = cloud;
      f.intrinsics.width = int(cloud->width), f.intrinsics.height = int(cloud->height);
      const Value fv = Value::make(f);
      out.push_back({std::string("real/") + name, fv, auto_floor(fv)});
    }
    return out;
  }();
  return all;
}

const char* const kMethods[] = {"segmentation.geometric", "segmentation.pcl_stock", "segmentation.pcl_organized"};

void run_method(benchmark::State& state, const std::string& type) {
  NodeHarness h(registry(), type);
  const auto& fs = frames();
  std::size_t k = 0, candidates = 0;
  for (auto _ : state) {
    const BenchFrame& f = fs[k++ % fs.size()];
    h.input("frame", f.frame).input("plane", f.plane);
    PortValues out = h.process();
    candidates += out.get<Segments>("segments").size();
  }
  state.counters["candidates/frame"] = benchmark::Counter(double(candidates) / double(std::max<std::size_t>(1, k)));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Every method on every frame, interleaved, `repeats` times: medians and ratios of one run.
int compare() {
  const auto& fs = frames();
  const int repeats = env_int("HOMESIGHT_BENCH_REPEATS", 5);
  const char* only = std::getenv("HOMESIGHT_BENCH_METHODS");
  std::vector<std::string> methods;
  for (const char* m : kMethods)
    if (!only || ("," + std::string(only) + ",").find("," + std::string(m) + ",") != std::string::npos)
      methods.push_back(m);
  const std::size_t nm = methods.size();
  std::vector<std::unique_ptr<NodeHarness>> nodes;
  for (const auto& m : methods) nodes.push_back(std::make_unique<NodeHarness>(registry(), m));
  std::vector<std::vector<double>> ms(nm), ms_sim(nm), ms_real(nm);
  std::vector<std::vector<std::vector<double>>> per_frame(nm, std::vector<std::vector<double>>(fs.size()));
  for (int r = 0; r < repeats; ++r)
    for (std::size_t fi = 0; fi < fs.size(); ++fi)
      for (std::size_t m = 0; m < nm; ++m) {
        const BenchFrame& f = fs[fi];
        nodes[m]->input("frame", f.frame).input("plane", f.plane);
        const auto t0 = std::chrono::steady_clock::now();
        PortValues out = nodes[m]->process();
        const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        benchmark::DoNotOptimize(out.get<Segments>("segments").data());
        ms[m].push_back(t);
        per_frame[m][fi].push_back(t);
        (f.name.rfind("sim/", 0) == 0 ? ms_sim : ms_real)[m].push_back(t);
      }
  std::printf("\nPer frame (median ms of %d repeats):\n%-28s", repeats, "frame");
  for (const auto& m : methods) std::printf(" %22s", m.c_str());
  std::printf("\n");
  for (std::size_t fi = 0; fi < fs.size(); ++fi) {
    std::printf("%-28s", fs[fi].name.c_str());
    for (std::size_t m = 0; m < nm; ++m) std::printf(" %22.2f", median(per_frame[m][fi]));
    std::printf("\n");
  }
  std::printf("\nSame-run comparison: %zu frames x %d repeats, one thread (median ms per frame)\n", fs.size(), repeats);
  std::printf("%-28s %10s %10s %10s\n", "method", "all", "simulated", "real");
  std::vector<double> med(nm);
  for (std::size_t m = 0; m < nm; ++m) {
    med[m] = median(ms[m]);
    std::printf("%-28s %10.2f %10.2f %10.2f\n", methods[m].c_str(), med[m], median(ms_sim[m]), median(ms_real[m]));
  }
  if (nm != 3) {
    std::printf("(HOMESIGHT_BENCH_METHODS chose %zu of the 3 methods: no speed-ups, no target check)\n", nm);
    return 0;
  }
  const double stock = med[1] / med[0], organized = med[2] / med[0];
  std::printf("speed-up over pcl_stock %.1fx, over pcl_organized %.1fx\n", stock, organized);
  const bool ok = med[0] <= 8.0 && stock >= 20.0 && organized >= 5.0;
  std::printf("targets (geometric <= 8 ms, >= 20x pcl_stock, >= 5x pcl_organized): %s\n", ok ? "met" : "NOT met");
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  // The allocator policy `homesight run` sets (framework/src/allocator.cpp): freed megabyte
  // buffers stay with the process. Under glibc's adaptive policy every method's times depended
  // on what the others allocated and freed (mmap threshold), e.g. pcl_organized 50 or 140 ms
  // with the same code, depending on the geometric node's temporaries. HOMESIGHT_MALLOC=default
  // measures under glibc's own policy.
  keep_freed_memory();
  for (const char* m : kMethods)
    benchmark::RegisterBenchmark(m, [m](benchmark::State& s) { run_method(s, m); })->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("%zu frames (simulated segmentation scenes + real scans)\n", frames().size());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return compare();
}
