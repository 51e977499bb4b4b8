// Training time of the §5.6 protocol (classifiers.mlp: 2 folds × 2 initialisations, 50 hidden
// units, iRprop−, early stopping) on the full-scale offline training set of
// pipelines/thesis/network.yaml with all four features concatenated (SIFT words, transformed RGB,
// hue, SPRH). The training rows come from a capture (bench/mlp/run.sh: a run of
// bench/mlp/features.yaml whose classifiers.mlp writes its gathered rows with `export`), so
// rendering and describing the training set is not timed:
//   HOMESIGHT_BENCH_MLP_SET=FILE    the exported training set (default out/bench-mlp/training_set.bin);
//                                   FILE.test, if present, holds the offline test's labelled views
//   HOMESIGHT_BENCH_THREADS=N       training threads (default 2)
// Training calls train_mlp_model(), the function classifiers.mlp's fit calls. Reported per network:
// epochs, best epoch, stop reason, validation MSE and accuracy; and the ensemble's recall on the
// offline test views.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "algorithms/mlp_model.h"

using namespace homesight;
using namespace homesight::classifiers;

namespace {

std::string env(const char* name, const std::string& otherwise) {
  const char* v = std::getenv(name);
  return v && *v ? v : otherwise;
}

std::string set_path() { return env("HOMESIGHT_BENCH_MLP_SET", "out/bench-mlp/training_set.bin"); }

// Null when there is no capture yet (scripts/bench.sh runs every bench: this one then skips).
const MlpTrainingSet* training_set() {
  static const std::unique_ptr<MlpTrainingSet> set = []() -> std::unique_ptr<MlpTrainingSet> {
    std::ifstream is(set_path(), std::ios::binary);
    if (!is) return nullptr;
    return std::make_unique<MlpTrainingSet>(MlpTrainingSet::read(is, set_path()));
  }();
  return set.get();
}

// The offline test's labelled views: label index (−1: never learnt) and raw row, one after another.
struct TestSet {
  std::vector<int> y;
  RowMatrix x;
};

TestSet test_set(Eigen::Index cols) {
  TestSet t;
  std::ifstream is(set_path() + ".test", std::ios::binary);
  std::vector<float> data;
  std::int32_t label;
  Eigen::VectorXf row(cols);
  while (is.read(reinterpret_cast<char*>(&label), sizeof label) &&
         is.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(cols * sizeof(float)))) {
    t.y.push_back(label);
    data.insert(data.end(), row.data(), row.data() + cols);
  }
  t.x = Eigen::Map<RowMatrix>(data.data(), static_cast<Eigen::Index>(t.y.size()), cols);
  return t;
}

void mlp_protocol(benchmark::State& state) {
  if (!training_set()) {
    state.SkipWithError(("no training set at " + set_path() + " (bench/mlp/run.sh captures it)").c_str());
    return;
  }
  const MlpTrainingSet& set = *training_set();
  MlpTrainSettings settings;
  settings.threads = std::atoi(env("HOMESIGHT_BENCH_THREADS", "2").c_str());
  MlpModel model;
  for (auto _ : state) {
    state.PauseTiming();
    MlpTrainingSet copy = set;
    state.ResumeTiming();
    model = train_mlp_model(std::move(copy), 2, 2, 1, settings);
  }
  int epochs = 0;
  for (const auto& n : model.networks) {
    const Json& s = n.summary;
    std::cout << std::setprecision(9) << "network fold " << n.fold << " init " << n.init << ": " << s["epochs"]
              << " epochs (best " << s["best_epoch"] << ", stop " << s["stop"] << "), validation mse "
              << s["validation_mse"].get<double>() << ", accuracy " << s["validation_accuracy"].get<double>()
              << ", train mse " << s["train_mse"].get<double>() << ", " << n.train_ms / 1000.0 << " s\n";
    epochs += s["epochs"].get<int>();
  }
  TestSet test = test_set(set.x.cols());
  std::size_t right = 0, learnt = 0;
  Eigen::VectorXf x(set.x.cols());
  for (Eigen::Index r = 0; r < test.x.rows(); ++r) {
    if (test.y[static_cast<std::size_t>(r)] < 0) continue;
    ++learnt;
    x = test.x.row(r).transpose();
    model.standardise(x);
    Eigen::Index best;
    model.predict(x).maxCoeff(&best);
    right += best == test.y[static_cast<std::size_t>(r)];
  }
  if (learnt) std::cout << "offline test: " << right << " of " << learnt << " labelled views right\n";
  state.SetLabel(std::to_string(set.x.rows()) + " views, " + std::to_string(set.x.cols()) + " inputs, " +
                 std::to_string(set.labels.size()) + " labels, " + std::to_string(settings.threads) + " threads");
  state.counters["epochs"] = epochs;
  state.counters["test_recall"] = learnt ? static_cast<double>(right) / static_cast<double>(learnt) : 0.0;
}

}  // namespace

BENCHMARK(mlp_protocol)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK_MAIN();
