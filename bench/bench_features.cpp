// Feature timings (BENCHMARKS.md, "Features and metrics"): one 10,000-point segment, one thread.
//   SPRH with 10,000 pairs ≤ 1 ms; each colour histogram ≤ 0.2 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <iostream>
#include <random>

#include "homesight/harness.h"
#include "homesight/runtime/plugin_loader.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/histogram.h"
#include "homesight/types/segment.h"

using namespace homesight;

namespace {

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    for (const auto& rec : load_plugins(*reg, {HOMESIGHT_PLUGIN_DIR}))
      if (!rec.loaded) std::cerr << "bench_features: plugin not loaded: " << rec.reason << "\n";
    return reg;
  }();
  return *r;
}

// A 10,000-point segment: an ellipsoid (about a mug's size, 1 m from the camera) with outward
// normals and random colours.
struct Segment10k {
  Frame frame;
  Segments segments;
  Normals normals;
  Segment10k() {
    constexpr int n = 10000;
    auto cloud = pcl::make_shared<Frame::Cloud>();
    auto normals_cloud = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
    std::mt19937 gen(1);
    std::uniform_int_distribution<int> colour(0, 255);
    const Eigen::Vector3f axes(0.06f, 0.08f, 0.05f), centre(0.05f, -0.02f, 1.0f);
    Segment seg;
    for (int i = 0; i < n; ++i) {
      const float z = 1.0f - 2.0f * (static_cast<float>(i) + 0.5f) / n;
      const float r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = static_cast<float>(i) * 2.39996323f;
      const Eigen::Vector3f s(r * std::cos(phi), r * std::sin(phi), z);
      pcl::PointXYZRGBA p;
      p.getVector3fMap() = centre + s.cwiseProduct(axes);
      p.r = static_cast<std::uint8_t>(colour(gen)), p.g = static_cast<std::uint8_t>(colour(gen));
      p.b = static_cast<std::uint8_t>(colour(gen)), p.a = 255;
      cloud->push_back(p);
      pcl::Normal nn;
      nn.getNormalVector3fMap() = s.cwiseQuotient(axes).normalized();
      normals_cloud->push_back(nn);
      seg.indices.push_back(i);
    }
    frame.cloud = cloud;
    segments = {seg};
    normals.normals = normals_cloud;
  }
};

const Segment10k& data() {
  static const Segment10k d;
  return d;
}

void run(benchmark::State& state, const char* type, const char* params, bool with_normals) {
  NodeHarness h(registry(), type, params);
  const Value frame = Value::make(data().frame), segs = Value::make(data().segments),
              normals = Value::make(data().normals);
  for (auto _ : state) {
    h.input("frame", frame).input("segments", segs);
    if (with_normals) h.input("normals", normals);
    PortValues out = h.process();
    benchmark::DoNotOptimize(out.get<Histograms>("histograms").front().bins.data());
  }
}

}  // namespace

static void BM_Sprh(benchmark::State& s) { run(s, "features.sprh", "", true); }
static void BM_SprhLinearSpreading(benchmark::State& s) { run(s, "features.sprh", "spreading: linear", true); }
static void BM_SprhEstimatedNormals(benchmark::State& s) { run(s, "features.sprh", "", false); }
static void BM_OpponentColor(benchmark::State& s) { run(s, "features.opponent_color", "", false); }
static void BM_OpponentColorLinear(benchmark::State& s) {
  run(s, "features.opponent_color", "spreading: linear", false);
}
static void BM_TransformedRgb(benchmark::State& s) { run(s, "features.transformed_rgb", "", false); }
static void BM_TransformedRgbLinear(benchmark::State& s) {
  run(s, "features.transformed_rgb", "spreading: linear", false);
}
static void BM_HueSaturation(benchmark::State& s) { run(s, "features.hue_saturation", "", false); }
static void BM_HueSaturationLinear(benchmark::State& s) {
  run(s, "features.hue_saturation", "spreading: linear", false);
}
static void BM_Vfh(benchmark::State& s) { run(s, "features.vfh", "", true); }
static void BM_Esf(benchmark::State& s) { run(s, "features.esf", "", false); }

BENCHMARK(BM_Sprh)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SprhLinearSpreading)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SprhEstimatedNormals)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpponentColor)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpponentColorLinear)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TransformedRgb)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TransformedRgbLinear)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HueSaturation)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HueSaturationLinear)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Vfh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Esf)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
