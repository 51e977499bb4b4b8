// `homesight learn --models DIR --add DATASET [--label NAME]` (thesis §7.6.2) end to end: a small
// simulated offline set, segmented, two features, two classifiers.knn; the first call builds the
// stores, the second adds an object and leaves every other object's model file byte-identical.
#include <filesystem>
#include <fstream>
#include <set>

#include "classifier_fixtures.h"

using namespace homesight;
using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

// Segmentation kept permissive (objects at 1 m fill the view, at 4 m they are beyond the thesis'
// 3 m range), so that every view of this tiny set teaches something; SPRH with few pairs, for time.
const char* kLearnPipeline = R"(pipeline: learn_objects
sources:
  train: {type: io.dataset, params: {path: "${dataset}"}}
nodes:
  floor:
    type: segmentation.calibrate_floor
    params: {mode: fit}
    inputs: {frame: source.frame}
  segment:
    type: segmentation.geometric
    params: {max_distance: 4.5, border_margin: 0.0, max_voxels: 100000}
    inputs: {frame: source.frame, plane: floor.plane}
  colour:
    type: features.opponent_color
    inputs: {frame: source.frame, segments: segment.segments}
  shape:
    type: features.sprh
    params: {pairs: 1000}
    inputs: {frame: source.frame, segments: segment.segments}
  knn_colour:
    type: classifiers.knn
    inputs: {histograms: colour.histograms, frame: source.frame, segments: segment.segments}
  knn_shape:
    type: classifiers.knn
    inputs: {histograms: shape.histograms, frame: source.frame, segments: segment.segments}
)";

// A dataset holding the samples of `all` whose object id is (or is not) `id`: a filtered
// index.jsonl next to hard links to the sample files.
std::set<int> subset(const std::string& all, const std::string& out, int id, bool keep) {
  fs::create_directories(out);
  std::ifstream in(all + "/index.jsonl");
  std::ofstream idx(out + "/index.jsonl");
  std::set<int> objects;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const int o = Json::parse(line).at("object_id").get<int>();
    if ((o == id) == keep) {
      idx << line << "\n";
      objects.insert(o);
    }
  }
  // Hard links, not symlinks: io.dataset refuses files that resolve outside the dataset.
  for (const char* d : {"cloud", "instance", "class"})
    fs::copy(all + "/" + d, out + "/" + d, fs::copy_options::recursive | fs::copy_options::create_hard_links);
  return objects;
}

std::vector<std::string> labels_of(const std::string& manifest) {
  return Json::parse(read_file(manifest)).at("labels").get<std::vector<std::string>>();
}

}  // namespace

TEST_CASE("homesight learn adds an object; the other objects' model files stay byte-identical") {
  TempDir dir("homesight-learn");
  const std::string all = dir / "all", models = dir / "models", pipeline = dir / "learn.yaml";
  const auto sim = run_cli(
      {"simulate", "--preset", "offline", "--objects", "3", "--per-angle", "2", "--threads", "2", "--out", all});
  REQUIRE_MESSAGE(sim.exit_code == 0, sim.err);
  int last = -1;
  {
    std::ifstream in(all + "/index.jsonl");
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) last = Json::parse(line).at("object_id").get<int>();
  }
  REQUIRE(last >= 0);
  REQUIRE(subset(all, dir / "known", last, false).size() == 2);
  REQUIRE(subset(all, dir / "new", last, true).size() == 1);
  write_file(pipeline, kLearnPipeline);

  // Without a pipeline, into an empty directory: a config error that says what is missing.
  const auto none = run_cli({"learn", "--models", models, "--add", dir / "known"});
  CHECK(none.exit_code == 2);
  CHECK(none.err.find("learn.yaml: missing") != std::string::npos);
  const auto no_data = run_cli({"learn", "--models", models, "--add", dir / "nowhere", "--pipeline", pipeline});
  CHECK(no_data.exit_code == 2);
  CHECK(no_data.err.find("no such dataset directory") != std::string::npos);

  // First call: builds one store per knn node from the known objects and keeps the pipeline.
  const auto first = run_cli({"learn", "--models", models, "--add", dir / "known", "--pipeline", pipeline, "--threads",
                              "2", "--out", dir / "run1", "--cache", dir / "cache"});
  REQUIRE_MESSAGE(first.exit_code == 0, first.err);
  CHECK(read_file(models + "/learn.yaml") == kLearnPipeline);
  CHECK(first.out.find("knn_colour: " + models + "/knn_colour (2 objects") != std::string::npos);
  std::map<std::string, std::string> before;
  for (const char* store : {"knn_colour", "knn_shape"}) {
    const std::string s = models + "/" + store;
    REQUIRE(labels_of(s + "/manifest.json").size() == 2);
    before[s + "/objects/0000.bin"] = read_file(s + "/objects/0000.bin");
    before[s + "/objects/0001.bin"] = read_file(s + "/objects/0001.bin");
    CHECK_FALSE(fs::exists(s + "/objects/0002.bin"));
  }

  // Second call: the new object's views, labelled by hand, with the stored pipeline.
  const auto second = run_cli({"learn", "--models", models, "--add", dir / "new", "--label", "new thing", "--threads",
                               "2", "--out", dir / "run2", "--cache", dir / "cache"});
  REQUIRE_MESSAGE(second.exit_code == 0, second.err);
  for (const auto& [path, bytes] : before) {
    CAPTURE(path);
    CHECK(read_file(path) == bytes);
  }
  std::map<std::string, int> examples;
  for (const char* store : {"knn_colour", "knn_shape"}) {
    CAPTURE(store);
    const std::string s = models + "/" + store;
    const auto labels = labels_of(s + "/manifest.json");
    REQUIRE(labels.size() == 3);
    CHECK(labels[2] == "new thing");
    CHECK(fs::exists(s + "/objects/0002.bin"));
    const Json m = Json::parse(read_file(s + "/manifest.json"));
    examples[store] = m["objects"][2]["examples"].get<int>();
    CHECK(examples[store] >= 6);  // selection saw the new object's views
    CHECK(m["objects"][2]["models"].size() >= 1);
  }
  // The run phase classified the new views against the grown store: they are known now.
  const Json results = Json::parse(read_file(dir / "run2/results.json"));
  const Json& run = results["nodes"]["knn_colour"]["run"];
  CHECK(run["unknown"].get<int>() < run["queries"].get<int>());

  // Learning the same views again (same parameters, same data) must not reuse the state cached
  // by the first learn of them: the store changed since, and its digest is a parameter.
  const auto again = run_cli({"learn", "--models", models, "--add", dir / "new", "--label", "new thing", "--out",
                              dir / "run3", "--cache", dir / "cache"});
  REQUIRE_MESSAGE(again.exit_code == 0, again.err);
  for (const char* store : {"knn_colour", "knn_shape"}) {
    CAPTURE(store);
    const Json m = Json::parse(read_file(models + "/" + store + "/manifest.json"));
    CHECK(m["labels"].size() == 3);  // views of a known label add to that object
    CHECK(m["objects"][2]["examples"].get<int>() == 2 * examples[store]);
  }
  for (const auto& [path, bytes] : before) CHECK(read_file(path) == bytes);

  // The manifest says how the histograms were made; a pipeline whose feature differs is refused.
  const Json shape = Json::parse(read_file(models + "/knn_shape/manifest.json"));
  CHECK(shape["feature_source"]["type"] == "features.sprh");
  CHECK(shape["feature_source"]["params"]["pairs"] == 1000);
  CHECK(shape["feature"] == "sprh");
  const auto other = run_cli({"learn", "--models", models, "--add", dir / "new", "--set", "shape.pairs=999", "--out",
                              dir / "run_other", "--cache", dir / "cache"});
  CHECK(other.exit_code == 2);
  CHECK(other.err.find(models + "/knn_shape: the models were made from the histograms of") != std::string::npos);
  CHECK(other.err.find("\"pairs\":999") != std::string::npos);
  for (const auto& [path, bytes] : before) CHECK(read_file(path) == bytes);

  // A damaged store is an error that names the file.
  write_file(models + "/knn_shape/objects/0001.bin", "garbage");
  const auto bad =
      run_cli({"learn", "--models", models, "--add", dir / "new", "--out", dir / "run4", "--cache", dir / "cache"});
  CHECK(bad.exit_code != 0);
  CHECK(bad.err.find("knn_shape/objects/0001.bin") != std::string::npos);
}

TEST_CASE("homesight learn: an empty or non-UTF-8 --label is a config error") {
  TempDir dir("homesight-learn-label");
  for (const std::string& label : {std::string(""), std::string("  "), std::string("caf\xe9")}) {
    const auto r = run_cli({"learn", "--models", dir / "models", "--add", dir.path(), "--label", label});
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--label") != std::string::npos);
  }
}
