// Metric timings (BENCHMARKS.md, "Features and metrics"): one query against 1,000 histograms of
// 625 bins, one thread, ≤ 0.3 ms for each of l2, chi2, jeffreys and squared_chord.
#include <benchmark/benchmark.h>

#include <iostream>
#include <random>

#include "homesight/components/metric.h"
#include "homesight/components/prepared_metric.h"
#include "homesight/registry.h"
#include "homesight/runtime/plugin_loader.h"

using namespace homesight;
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

namespace {

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    for (const auto& rec : load_plugins(*reg, {HOMESIGHT_PLUGIN_DIR}))
      if (!rec.loaded) std::cerr << "bench_metrics: plugin not loaded: " << rec.reason << "\n";
    return reg;
  }();
  return *r;
}

std::shared_ptr<DistanceMetric> metric(const std::string& name) {
  auto m = std::dynamic_pointer_cast<DistanceMetric>(registry().create_component("metric", name));
  if (!m) throw std::runtime_error("no metric " + name);
  return m;
}

// L1-normalised histograms like SPRH's: a third of the bins empty.
Matrix histograms(Eigen::Index rows, Eigen::Index bins, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Matrix m(rows, bins);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < bins; ++c) m(r, c) = u(gen) < 0.33f ? 0.0f : u(gen);
    m.row(r) /= m.row(r).sum();
  }
  return m;
}

struct Data {
  Matrix models = histograms(1000, 625, 1);
  Eigen::VectorXf query = histograms(1, 625, 2).row(0).transpose();
};
const Data& data() {
  static const Data d;
  return d;
}

void query(benchmark::State& state, const char* name) {
  auto m = metric(name);
  m->set_layout({5, 5, 5, 5});
  Eigen::VectorXf out(data().models.rows());
  for (auto _ : state) {
    m->distances(data().query, data().models, out);
    benchmark::DoNotOptimize(out.data());
  }
}

void prepared_query(benchmark::State& state, const char* name) {
  auto m = metric(name);
  auto* p = dynamic_cast<const PreparedMetric*>(m.get());
  if (!p) {
    state.SkipWithError("not a PreparedMetric");
    return;
  }
  const Matrix prep = p->prepare(data().models);
  Eigen::VectorXf out(data().models.rows());
  for (auto _ : state) {
    p->prepared_distances(data().query, data().models, prep, out);
    benchmark::DoNotOptimize(out.data());
  }
}

void one_pair(benchmark::State& state, const char* name, std::vector<int> layout) {
  auto m = metric(name);
  m->set_layout(layout);
  Eigen::Index bins = 1;
  for (int n : layout) bins *= n;
  const Matrix pair = histograms(2, bins, 3);
  const Eigen::VectorXf a = pair.row(0).transpose(), b = pair.row(1).transpose();
  for (auto _ : state) benchmark::DoNotOptimize(m->distance(a, b));
}

}  // namespace

BENCHMARK_CAPTURE(query, l2, "l2")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(query, l1, "l1")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(query, chi2, "chi2")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(query, jeffreys, "jeffreys")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(query, squared_chord, "squared_chord")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(prepared_query, jeffreys, "jeffreys")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(prepared_query, squared_chord, "squared_chord")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(one_pair, diffusion_625, "diffusion", std::vector<int>{5, 5, 5, 5})->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(one_pair, emd_1d_625, "emd", std::vector<int>{625})->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(one_pair, emd_3x3x3x3, "emd", std::vector<int>{3, 3, 3, 3})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
