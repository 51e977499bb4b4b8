// Classifier timings (BENCHMARKS.md, "Classifiers") on an offline set of the full size: 52
// objects × 6 viewing angles × 70 views from 1 to 4 m (21,840 views, the count of `homesight
// simulate --preset offline --scale full`), three features — SPRH 5×5 (625 bins), opponent
// colour 16×16 (256) and transformed RGB 32 (96).
//   - model selection per feature on 2 threads (≤ 30 s each)
//   - search of the three features for one object (≤ 0.5 ms), kd-tree and scan
//   - MLP training on the three features concatenated (977 inputs), 2 threads (≤ 2 min)
//   - MLP inference per object (≤ 50 µs)
//
// Where the views come from (the first that is set):
//   HOMESIGHT_BENCH_VIEWS=FILE.jsonl       every view, read as is;
//   HOMESIGHT_BENCH_SEED_VIEWS=FILE.jsonl  real features of a small simulated offline run (a few
//       views per object and angle, see BENCHMARKS.md, bench/bench_classifiers_views.py), expanded
//       to 70 views per object and angle by expand_views(): interpolation along the distance
//       between the real views, plus the sampling noise of a histogram of kSeedCounts counts;
//   neither: synthetic histograms (make_views: a base per object and angle drifting with distance).
// One view per line: {"id", "label", "angle" (index), "distance" (m), "sprh": [...],
// "opponent_color": [...], "transformed_rgb": [...]}. HOMESIGHT_BENCH_SCALE=0.25 shrinks the
// synthetic or expanded set (fewer objects).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>

#include "homesight/harness.h"
#include "homesight/json.h"
#include "homesight/registry.h"
#include "homesight/runtime/plugin_loader.h"
#include "homesight/types/frame.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"

using namespace homesight;

namespace {

const char* kFeatures[3] = {"sprh", "opponent_color", "transformed_rgb"};
const int kBins[3] = {625, 256, 96};

Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    for (const auto& rec : load_plugins(*reg, {HOMESIGHT_PLUGIN_DIR}))
      if (!rec.loaded) std::cerr << "bench_classifiers: plugin not loaded: " << rec.reason << "\n";
    return reg;
  }();
  return *r;
}

struct View {
  std::string id, label;
  int angle = 0;
  double distance = 0;
  Eigen::VectorXf h[3];
};

Eigen::VectorXf sparse_random(std::mt19937& rng, int bins, float empty) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Eigen::VectorXf h(bins);
  for (int i = 0; i < bins; ++i) h[i] = u(rng) < empty ? 0.0f : u(rng) * u(rng);
  return h / h.sum();
}

// Per object and angle: a base histogram and a "far" one; a view at distance d mixes them
// ((d − 1) / 3 of the far one: the object shrinks, its shape sampling coarsens) and adds noise
// (5% of the mass, as sensor noise and segmentation jitter do). Objects of a family (three sofas,
// three chairs, ...) share their shape base across colours, as in the thesis' set.
std::vector<View> make_views(double scale) {
  const int objects = std::max(2, static_cast<int>(std::lround(52 * scale))), angles = 6, per_angle = 70;
  std::mt19937 rng(2024);
  std::vector<View> views;
  std::vector<Eigen::VectorXf> shape_base, shape_far;
  for (int o = 0; o < objects; ++o) {
    for (int a = 0; a < angles; ++a) {
      Eigen::VectorXf base[3], far[3];
      for (int f = 0; f < 3; ++f) {
        const bool shared_shape = f == 0 && o % 4 != 0;  // families of four share a shape
        if (shared_shape) {
          base[f] = shape_base[static_cast<std::size_t>((o / 4 * 4) * angles + a)];
          far[f] = shape_far[static_cast<std::size_t>((o / 4 * 4) * angles + a)];
        } else {
          base[f] = sparse_random(rng, kBins[f], f == 0 ? 0.3f : 0.6f);
          far[f] = sparse_random(rng, kBins[f], f == 0 ? 0.3f : 0.6f);
        }
      }
      shape_base.push_back(base[0]);
      shape_far.push_back(far[0]);
      for (int v = 0; v < per_angle; ++v) {
        View w;
        w.label = "object " + std::to_string(o);
        w.id = "o" + std::to_string(o) + "_a" + std::to_string(a) + "_v" + std::to_string(v);
        w.angle = a;
        // The robot drives back and forth: distances in a shuffled order.
        w.distance = 1.0 + 3.0 * ((v * 37) % per_angle) / (per_angle - 1.0);
        const float t = static_cast<float>((w.distance - 1.0) / 3.0);
        for (int f = 0; f < 3; ++f) {
          Eigen::VectorXf h = (1 - t) * base[f] + t * far[f] + 0.05f * sparse_random(rng, kBins[f], 0.7f);
          w.h[f] = h / h.sum();
        }
        views.push_back(std::move(w));
      }
    }
  }
  return views;
}

std::vector<View> read_views(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::vector<View> views;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const Json j = Json::parse(line);
    View w;
    w.id = j.at("id").get<std::string>();
    w.label = j.at("label").get<std::string>();
    w.angle = j.at("angle").get<int>();
    w.distance = j.at("distance").get<double>();
    for (int f = 0; f < 3; ++f) {
      const auto v = j.at(kFeatures[f]).get<std::vector<float>>();
      w.h[f] = Eigen::Map<const Eigen::VectorXf>(v.data(), static_cast<Eigen::Index>(v.size()));
    }
    views.push_back(std::move(w));
  }
  return views;
}

// The distances of the simulator's offline preset (plugins/io/src/algorithms/simulator/presets.cpp): K
// evenly spaced over 1-4 m, visited out and back.
double offline_distance(int v, int views) {
  const int out = (views + 1) / 2;
  const int j = v < out ? 2 * v : 2 * (views - 1 - v) + 1;
  return 1.0 + 3.0 * j / (views - 1);
}

// How many counts a histogram's sampling noise corresponds to: SPRH draws 10,000 point pairs;
// the colour histograms count a segment's points (a few thousand at 1-4 m). One figure for all.
constexpr float kSeedCounts = 2000.0f;

// 70 views per (object, angle) from the real ones: at each offline distance, the histogram
// linearly interpolated between the two real views whose distances bracket it (the nearest beyond
// the ends), plus per-bin noise of a fresh draw of kSeedCounts counts, h_i + sqrt(h_i / N)·g with
// g ~ N(0, 1), clipped at 0 and renormalised. An angle without any real view borrows the nearest
// angle's. Deterministic (seed 2024).
std::vector<View> expand_views(const std::vector<View>& seed, double scale) {
  std::map<std::pair<std::string, int>, std::vector<const View*>> groups;
  std::vector<std::string> labels;
  for (const auto& v : seed) {
    if (groups.find({v.label, v.angle}) == groups.end() &&
        std::find(labels.begin(), labels.end(), v.label) == labels.end())
      labels.push_back(v.label);
    groups[{v.label, v.angle}].push_back(&v);
  }
  const std::size_t keep = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(labels.size() * scale)));
  if (labels.size() > keep) labels.resize(keep);
  std::mt19937 rng(2024);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::vector<View> out;
  const int per_angle = 70;
  for (const auto& label : labels)
    for (int a = 0; a < 6; ++a) {
      // Where segmentation missed every real view of an angle, the nearest angle's views stand in.
      auto it = groups.find({label, a});
      for (int step = 1; it == groups.end() && step <= 3; ++step) {
        it = groups.find({label, (a + step) % 6});
        if (it == groups.end()) it = groups.find({label, (a + 6 - step) % 6});
      }
      if (it == groups.end()) continue;
      auto real = it->second;
      std::sort(real.begin(), real.end(), [](const View* x, const View* y) { return x->distance < y->distance; });
      for (int k = 0; k < per_angle; ++k) {
        View w;
        w.label = label;
        w.angle = a;
        w.id = label + "_a" + std::to_string(a) + "_v" + std::to_string(k);
        w.distance = offline_distance(k, per_angle) + 0.02 * g(rng);
        std::size_t hi = 0;
        while (hi < real.size() && real[hi]->distance < w.distance) ++hi;
        const View* p = real[hi == 0 ? 0 : hi - 1];
        const View* q = real[hi == real.size() ? real.size() - 1 : hi];
        const double span = q->distance - p->distance;
        const float t = span > 1e-9 ? static_cast<float>((w.distance - p->distance) / span) : 0.0f;
        for (int f = 0; f < 3; ++f) {
          Eigen::VectorXf h = (1 - t) * p->h[f] + t * q->h[f];
          for (Eigen::Index i = 0; i < h.size(); ++i)
            h[i] = std::max(0.0f, h[i] + std::sqrt(h[i] / kSeedCounts) * g(rng));
          w.h[f] = h / std::max(h.sum(), 1e-12f);
        }
        out.push_back(std::move(w));
      }
    }
  return out;
}

const std::vector<View>& views() {
  static const std::vector<View> v = [] {
    const char* file = std::getenv("HOMESIGHT_BENCH_VIEWS");
    const char* seed = std::getenv("HOMESIGHT_BENCH_SEED_VIEWS");
    const char* scale_text = std::getenv("HOMESIGHT_BENCH_SCALE");
    const double scale = scale_text ? std::atof(scale_text) : 1.0;
    std::vector<View> out;
    std::string what;
    if (file) {
      out = read_views(file);
      what = " views from " + std::string(file);
    } else if (seed) {
      const auto real = read_views(seed);
      out = expand_views(real, scale);
      what = " views expanded from " + std::to_string(real.size()) + " real ones in " + std::string(seed);
    } else {
      out = make_views(scale);
      what = " synthetic views";
    }
    std::size_t labels = 0;
    {
      std::vector<std::string> l;
      for (const auto& w : out) l.push_back(w.label);
      std::sort(l.begin(), l.end());
      labels = static_cast<std::size_t>(std::unique(l.begin(), l.end()) - l.begin());
    }
    std::cerr << "bench_classifiers: " << out.size() << what << " (" << labels << " objects)\n";
    return out;
  }();
  return v;
}

Histogram histogram(const Eigen::VectorXf& bins, int f) {
  Histogram h;
  h.bins = bins;
  h.feature = kFeatures[f];
  h.layout = f == 0 ? std::vector<int>{5, 5, 5, 5} : f == 1 ? std::vector<int>{16, 16} : std::vector<int>{96};
  return h;
}

Frame truth(const View& v) {
  Frame fr;
  fr.object_label = v.label;
  fr.viewing_angle = v.angle * 1.0471975511965976;
  fr.distance = v.distance;
  return fr;
}

// Training samples for a node whose `histograms` port gets the given features.
std::vector<TrainingSample> training(NodeHarness& h, const std::vector<int>& features) {
  std::vector<TrainingSample> out;
  out.reserve(views().size());
  for (const auto& v : views()) {
    SampleInfo info;
    info.id = v.id;
    TrainingSample s = h.training_sample(info);
    for (int f : features) s.inputs.add(s.inputs.slot("histograms"), Value::make(Histograms{histogram(v.h[f], f)}));
    s.inputs.add(s.inputs.slot("frame"), Value::make(truth(v)));
    out.push_back(std::move(s));
  }
  return out;
}

std::uintmax_t directory_bytes(const std::string& dir) {
  std::uintmax_t n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) n += e.file_size();
  return n;
}

std::string temp_dir() {
  static const std::string d = (std::filesystem::temp_directory_path() / "homesight-bench-classifiers").string();
  return d;
}

// Fitted knn nodes, one per feature (fitted once, shared by the search benchmarks).
NodeHarness& knn(int f, const std::string& search) {
  static std::map<std::string, std::unique_ptr<NodeHarness>> nodes;
  const std::string key = std::to_string(f) + search;
  auto& n = nodes[key];
  if (!n) {
    n = std::make_unique<NodeHarness>(
        registry(), "classifiers.knn",
        "threads: 2\nsearch: " + search + "\nmodels_dir: " + temp_dir() + "/" + kFeatures[f]);
    n->fit(training(*n, {f}));
  }
  return *n;
}

void model_selection(benchmark::State& state) {
  const int f = static_cast<int>(state.range(0));
  Json report;
  for (auto _ : state) {
    state.PauseTiming();
    NodeHarness n(registry(), "classifiers.knn", "threads: 2\nmodels_dir: " + temp_dir() + "/sel_" + kFeatures[f]);
    auto samples = training(n, {f});
    state.ResumeTiming();
    n.fit(samples);
    state.PauseTiming();
    report = n.node().report();
    state.ResumeTiming();
  }
  state.SetLabel(kFeatures[f]);
  state.counters["views"] = static_cast<double>(views().size());
  state.counters["models"] = report["models"].get<double>();
  state.counters["store_MB"] = static_cast<double>(directory_bytes(temp_dir() + "/sel_" + kFeatures[f])) / 1e6;
}

// Queries: training views with fresh noise (2% of the mass), made before timing starts.
std::vector<std::array<Histograms, 3>> make_queries(std::size_t n) {
  std::vector<std::array<Histograms, 3>> q(n);
  const auto& v = views();
  std::mt19937 rng(7);
  for (std::size_t i = 0; i < n; ++i) {
    const View& w = v[(i * 7919) % v.size()];
    for (int f = 0; f < 3; ++f) {
      Eigen::VectorXf x = w.h[f] + 0.02f * sparse_random(rng, kBins[f], 0.7f);
      q[i][static_cast<std::size_t>(f)] = Histograms{histogram(x / x.sum(), f)};
    }
  }
  return q;
}

void search_three(benchmark::State& state, const std::string& search) {
  NodeHarness* nodes[3] = {&knn(0, search), &knn(1, search), &knn(2, search)};
  const auto queries = make_queries(4096);
  std::size_t q = 0, known = 0, calls = 0;
  for (auto _ : state) {
    const auto& query = queries[q++ % queries.size()];
    for (int f = 0; f < 3; ++f) {
      nodes[f]->input("histograms", Value::make(query[static_cast<std::size_t>(f)]));
      auto out = nodes[f]->process();
      known += out.get<ScoresList>("scores")[0].values.sum() > 0;
      ++calls;
    }
  }
  state.SetLabel("3 features, " + search);
  state.counters["recognised"] = static_cast<double>(known) / static_cast<double>(std::max<std::size_t>(calls, 1));
  std::uintmax_t bytes = 0;
  for (int f = 0; f < 3; ++f) bytes += directory_bytes(temp_dir() + "/" + kFeatures[f]);
  state.counters["stores_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["models"] = nodes[0]->node().report()["models"].get<double>() +
                             nodes[1]->node().report()["models"].get<double>() +
                             nodes[2]->node().report()["models"].get<double>();
}

// One feature's search, to see where the kd-tree pays: range(0) = feature, range(1) = 1 for the
// kd-tree, 0 for the scan.
void search_feature(benchmark::State& state) {
  const int f = static_cast<int>(state.range(0));
  const std::string search = state.range(1) ? "kdtree" : "scan";
  NodeHarness& node = knn(f, search);
  const auto queries = make_queries(4096);
  std::size_t q = 0;
  for (auto _ : state) {
    node.input("histograms", Value::make(queries[q++ % queries.size()][static_cast<std::size_t>(f)]));
    benchmark::DoNotOptimize(node.process());
  }
  state.SetLabel(std::string(kFeatures[f]) + ", " + search);
  state.counters["models"] = node.node().report()["models"].get<double>();
}

NodeHarness& trained_mlp() {
  static std::unique_ptr<NodeHarness> n;
  if (!n) {
    n = std::make_unique<NodeHarness>(registry(), "classifiers.mlp", "threads: 2");
    n->fit(training(*n, {0, 1, 2}));
  }
  return *n;
}

void mlp_training(benchmark::State& state) {
  Json report;
  for (auto _ : state) {
    state.PauseTiming();
    NodeHarness n(registry(), "classifiers.mlp", "threads: 2");
    auto samples = training(n, {0, 1, 2});
    state.ResumeTiming();
    n.fit(samples);
    state.PauseTiming();
    report = n.node().report();
    state.ResumeTiming();
  }
  const Json& net = report["networks"][0];
  state.SetLabel("977 inputs, 50 hidden, " + std::to_string(report["labels"].size()) + " labels");
  state.counters["epochs"] = net["epochs"].get<double>();
  state.counters["validation_accuracy"] = net["validation_accuracy"].get<double>();
}

void mlp_inference(benchmark::State& state) {
  NodeHarness& n = trained_mlp();
  const auto queries = make_queries(4096);
  std::size_t q = 0;
  for (auto _ : state) {
    const auto& query = queries[q++ % queries.size()];
    for (int f = 0; f < 3; ++f) n.input("histograms", Value::make(query[static_cast<std::size_t>(f)]));
    benchmark::DoNotOptimize(n.process());
  }
  state.SetLabel("977 inputs, one segment");
}

}  // namespace

BENCHMARK(model_selection)->Arg(0)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK_CAPTURE(search_three, auto, std::string("auto")) -> Unit(benchmark::kMicrosecond) -> Iterations(2000);
BENCHMARK_CAPTURE(search_three, kdtree, std::string("kdtree"))->Unit(benchmark::kMicrosecond)->Iterations(2000);
BENCHMARK_CAPTURE(search_three, scan, std::string("scan"))->Unit(benchmark::kMicrosecond)->Iterations(2000);
BENCHMARK(search_feature)->ArgsProduct({{0, 1, 2}, {1, 0}})->Unit(benchmark::kMicrosecond)->Iterations(2000);
BENCHMARK(mlp_training)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(mlp_inference)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
