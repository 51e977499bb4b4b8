// A classifier refitted after one of its parameters changed reads segments, features and the
// ground truth (classifiers.ground_truth) from the cache: the training source renders no frame.
// Checked by call counts on the thesis pipelines, shrunk (knn.yaml: the nearest neighbours;
// network.yaml: the networks), and the refit's results equal a cold run of the changed pipeline.
#include <filesystem>

#include "homesight/json.h"
#include "test_support.h"

using namespace homesight;

namespace {

struct Pipeline {
  std::string file;
  std::vector<std::string> vars;
};

std::vector<std::string> run_args(const Pipeline& p, const std::string& out, const std::string& cache,
                                  const std::vector<std::string>& sets = {}) {
  std::vector<std::string> a{"run", test::source_dir() + "/" + p.file, "--threads", "2", "--out", out, "--cache",
                             cache};
  for (const auto& v : p.vars) a.insert(a.end(), {"--var", v});
  for (const auto& s : sets) a.insert(a.end(), {"--set", s});
  return a;
}

// results.json without `timing`, the only wall-clock figures.
std::string without_timing(const std::string& run_dir) {
  Json r = Json::parse(test::read_file(run_dir + "/results.json"));
  r.erase("timing");
  return r.dump(2);
}

Json profile_row(const std::string& run_dir, const std::string& node) {
  for (const auto& row : Json::parse(test::read_file(run_dir + "/profile.json")))
    if (row.value("node", "") == node) return row;
  FAIL("no profile row for " << node << " in " << run_dir);
  return Json();
}

// Cold, then refit with `change` into the same cache, then the changed pipeline cold.
void check_refit(const Pipeline& p, const std::string& change, const std::string& refitted,
                 const std::vector<std::string>& cached_features) {
  test::TempDir tmp("homesight-refit");
  const std::string cache = tmp / "cache";
  const auto cold = test::run_cli(run_args(p, tmp / "cold", cache));
  REQUIRE_MESSAGE(cold.exit_code == 0, cold.err);
  REQUIRE(profile_row(tmp / "cold", "train")["calls"].get<long>() > 0);

  const auto refit = test::run_cli(run_args(p, tmp / "refit", cache, {change}));
  REQUIRE_MESSAGE(refit.exit_code == 0, refit.err);
  CHECK(profile_row(tmp / "refit", "train")["calls"].get<long>() == 0);  // no training frame rendered
  CHECK(profile_row(tmp / "refit", refitted)["state"] == "fit");         // and the classifier did refit
  CHECK(profile_row(tmp / "refit", "truth")["calls"].get<long>() == 0);
  CHECK(profile_row(tmp / "refit", "truth")["cache_hits"].get<long>() > 0);
  for (const auto& f : cached_features) CHECK_MESSAGE(profile_row(tmp / "refit", f)["calls"].get<long>() == 0, f);

  const auto changed = test::run_cli(run_args(p, tmp / "changed", tmp / "fresh-cache", {change}));
  REQUIRE_MESSAGE(changed.exit_code == 0, changed.err);
  CHECK(without_timing(tmp / "refit") == without_timing(tmp / "changed"));
  CHECK(without_timing(tmp / "refit") != without_timing(tmp / "cold"));  // the change changed something
}

}  // namespace

TEST_CASE("knn.yaml: another metric is refitted from the cache without rendering the training set") {
  check_refit({"pipelines/thesis/knn.yaml", {"objects=3", "per_angle=6", "test_per_angle=2", "online_frames=10"}},
              "knn_sprh.metric=l2", "knn_sprh", {"sprh", "opp", "trgb", "segment", "normals"});
}

TEST_CASE("network.yaml: a network of another size is retrained from the cache without rendering") {
  check_refit({"pipelines/thesis/network.yaml",
               {"objects=2", "per_angle=3", "test_per_angle=1", "online_frames=10", "folds=1", "inits=1"}},
              "mlp_trgb.hidden=7", "mlp_trgb", {"sift", "trgb", "hue", "sprh", "segment"});
}
