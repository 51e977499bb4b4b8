// Multi-view fusion on the simulator's online home (--scale small: 8 objects, 40 frames of a robot
// tour), end to end through the executor: simulator -> geometric segmentation -> a deterministic
// noisy per-view classifier (built here: the classifiers plugin is tested on its own) ->
// multiview.position / multiview.sectors -> map.semantic.
//   * ordered execution: the same maps and files for threads 1 and 2;
//   * multi-view recall is higher than single-view recall for the same classifier;
//   * the map picture is produced and contains every object's label.
// HOMESIGHT_FUSION_PICTURES=DIR copies the map picture there (to look at it); with
// HOMESIGHT_FUSION_FULL=1 the full online home (23 objects, 150 frames) is run too.
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "../fusion/fusion_fixtures.h"
#include "algorithms/ground_truth.h"
#include "homesight/node.h"
#include "homesight/params.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

std::uint64_t fnv(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}
double unit(std::uint64_t h) { return double(h >> 11) / double(1ull << 53); }

// A per-view classifier of known quality: for a candidate that shows an object (instance image),
// the truth wins with probability `accuracy`, else one of the other room objects does; scores are
// a noisy softmax-like vector over the room's object names. Every number is a hash of (seed,
// sample id, segment): deterministic, independent of threads and call order.
class NoisyOracle : public Node {
 public:
  static void declare(Contract& c) {
    c.doc("test: ground truth with seeded confusion");
    c.input<Frame>("frame", "frame with instance image");
    c.input<Segments>("segments", "candidates");
    c.output<ScoresList>("scores", "per candidate");
    c.param_float("accuracy", 0.5, "probability that a view's top label is right").range(0, 1);
    c.param_int("seed", 1, "seed").min(0);
  }
  void configure(const Params& p) override {
    accuracy_ = p.number("accuracy");
    seed_ = std::uint64_t(p.integer("seed"));
  }
  void process(ProcessContext& ctx) override {
    const auto names = fusion::object_names(ctx.sample().meta);
    std::vector<std::string> labels;
    for (const auto& [id, name] : names) labels.push_back(name);
    const Frame& f = ctx.in<Frame>("frame");
    ScoresList out;
    for (std::size_t k = 0; k < ctx.in<Segments>("segments").size(); ++k) {
      const Segment& s = ctx.in<Segments>("segments")[k];
      const std::string truth = fusion::truth_label(f, s, names, 0.5);
      const std::uint64_t h = fnv(ctx.sample().id + "#" + std::to_string(k), seed_ * 7919 + 17);
      std::vector<float> v(labels.size());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(0.2 * unit(fnv(labels[i], h)));
      std::size_t top = std::size_t(unit(h ^ 0x9e3779b97f4a7c15ull) * double(labels.size())) %
                        std::max<std::size_t>(labels.size(), 1);
      const long ti = std::find(labels.begin(), labels.end(), truth) - labels.begin();
      if (!truth.empty() && std::size_t(ti) < labels.size()) {
        if (unit(h) < accuracy_)
          top = std::size_t(ti);
        else if (top == std::size_t(ti))
          top = (top + 1) % labels.size();
      }
      if (!v.empty()) v[top] += 0.6f;
      float sum = 0;
      for (float x : v) sum += x;
      for (float& x : v) x /= sum;
      out.push_back(fusiontest::scores(labels, v));
    }
    ctx.out("scores", std::move(out));
  }

 private:
  double accuracy_ = 0.5;
  std::uint64_t seed_ = 1;
};

Registry& registry() {
  static Registry& r = []() -> Registry& {
    Registry& reg = test::plugin_registry();
    reg.node<NoisyOracle>("test.noisy_oracle");
    return reg;
  }();
  return r;
}

std::string pipeline(const std::string& scale) {
  return "pipeline: multiview_sim\n"
         "sources:\n"
         "  test: {type: io.simulator, params: {preset: online, scale: " +
         scale +
         "}}\n"
         "settings: {fit_source: test}\n"
         "nodes:\n"
         "  floor: {type: segmentation.calibrate_floor, params: {mode: fit}, inputs: {frame: source.frame}}\n"
         "  geometric: {type: segmentation.geometric, inputs: {frame: source.frame, plane: floor.plane}}\n"
         "  classifier: {type: test.noisy_oracle, params: {accuracy: 0.5}, inputs: {frame: source.frame, segments: "
         "geometric.segments}}\n"
         "  position: {type: multiview.position, inputs: {frame: source.frame, segments: geometric.segments, scores: "
         "classifier.scores}}\n"
         "  sectors: {type: multiview.sectors, inputs: {frame: source.frame, segments: geometric.segments, scores: "
         "classifier.scores}}\n"
         "  map: {type: map.semantic, inputs: {frame: source.frame, map: sectors.map, decisions: sectors.decisions, "
         "segments: geometric.segments}}\n";
}

struct Run {
  RunSummary summary;
  std::string dir;
};

Run run_sim(const test::TempDir& tmp, const std::string& scale, int threads) {
  const std::string file = tmp / ("multiview_sim_" + scale + ".yaml");
  test::write_file(file, pipeline(scale));
  const Graph g = load_graph(file, registry());
  RunOptions o;
  o.out_dir = tmp / ("run-" + scale + "-t" + std::to_string(threads));
  o.use_cache = false;
  o.timing_table = false;
  o.threads = threads;
  o.on_error = int(OnError::Abort);
  Run r{homesight::run(g, registry(), o), o.out_dir};
  return r;
}

void check_map_files(const Run& r, const std::string& name) {
  const std::string art = r.dir + "/artifacts/map";
  const Json j = Json::parse(test::read_file(art + "/semantic_map.json"));
  const std::string svg = test::read_file(art + "/semantic_map.svg");
  const cv::Mat png = cv::imread(art + "/semantic_map.png");
  REQUIRE(!png.empty());
  CHECK(png.cols == j["picture"]["width"].get<int>());
  CHECK(j["trajectory"].size() == j["frames"].get<std::size_t>());
  CHECK(j["floor"]["cells"].get<int>() > 1000);
  REQUIRE(j["objects"].size() > 0);
  for (const Json& o : j["objects"]) {
    const std::string text = "#" + std::to_string(o["id"].get<int>()) + " " + o["label"].get<std::string>();
    CHECK_MESSAGE(svg.find(">" + text + "</text>") != std::string::npos, text);
    if (o["snapshot"].is_string()) CHECK(fs::file_size(art + "/" + o["snapshot"].get<std::string>()) > 100);
  }
  if (const char* dir = std::getenv("HOMESIGHT_FUSION_PICTURES")) {
    fs::copy_file(art + "/semantic_map.png", std::string(dir) + "/" + name + ".png",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(art + "/semantic_map.json", std::string(dir) + "/" + name + ".json",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(art + "/semantic_map.svg", std::string(dir) + "/" + name + ".svg",
                  fs::copy_options::overwrite_existing);
  }
}

}  // namespace

TEST_CASE("online home (small): same maps for 1 and 2 threads, multi-view beats single-view, the map is drawn") {
  test::TempDir tmp("homesight-fusion-online");
  const Run one = run_sim(tmp, "small", 1);
  const Run two = run_sim(tmp, "small", 2);
  REQUIRE(one.summary.failed == 0);
  REQUIRE(one.summary.samples == 40);
  const Json& n1 = one.summary.results["nodes"];
  const Json& n2 = two.summary.results["nodes"];
  // Ordered nodes see the frames in order: identical maps, decisions and files.
  CHECK(n1["position"] == n2["position"]);
  CHECK(n1["sectors"] == n2["sectors"]);
  CHECK(n1["map"] == n2["map"]);
  CHECK(test::read_file(one.dir + "/artifacts/map/semantic_map.json") ==
        test::read_file(two.dir + "/artifacts/map/semantic_map.json"));
  CHECK(test::read_file(one.dir + "/artifacts/map/semantic_map.svg") ==
        test::read_file(two.dir + "/artifacts/map/semantic_map.svg"));

  for (const char* node : {"position", "sectors"}) {
    const Json& rc = n1[node]["recall"];
    const std::string line = std::string(node) + ": " + rc.dump();
    MESSAGE(line);
    CHECK(rc["views"].get<int>() >= 20);  // candidates that show an object
    // The classifier is right on about half of the views; fusing the views of each object fixes most.
    CHECK(rc["single_view"].get<double>() < 0.65);
    CHECK(rc["multi_view"].get<double>() > rc["single_view"].get<double>() + 0.15);
    CHECK(rc["object_recall"].get<double>() >= 0.6);
  }
  // The small tour is the first 40 frames of the loop: the robot comes close enough (3 m, the
  // segmentation's range) to a few of the room's 8 objects.
  CHECK(n1["sectors"]["objects"].get<std::size_t>() >= 2);
  CHECK(n1["sectors"]["recall"]["objects"].get<std::size_t>() >= 2);
  check_map_files(one, "online_small");
}

TEST_CASE("online home (full): the map of 23 objects" *
          doctest::skip(std::getenv("HOMESIGHT_FUSION_FULL") == nullptr)) {
  test::TempDir tmp("homesight-fusion-online-full");
  const Run r = run_sim(tmp, "full", 2);
  CHECK(r.summary.failed == 0);
  const std::string s = "sectors: " + r.summary.results["nodes"]["sectors"]["recall"].dump();
  MESSAGE(s);
  const std::string p = "position: " + r.summary.results["nodes"]["position"]["recall"].dump();
  MESSAGE(p);
  check_map_files(r, "online_full");
}

TEST_CASE("pipelines/multiview_online.yaml validates: the end-to-end chain with the real classifiers") {
  const Graph g = load_graph(test::source_dir() + "/pipelines/multiview_online.yaml", test::plugin_registry());
  for (const char* node : {"majority", "hierarchical", "combined", "position", "sectors", "map"})
    CHECK(g.find_node(node) != nullptr);
  CHECK(g.find_node("sectors")->node_type->contract.concurrency() == Concurrency::Ordered);
  CHECK(g.find_node("position")->node_type->contract.concurrency() == Concurrency::Ordered);
  CHECK(g.find_node("map")->node_type->contract.concurrency() == Concurrency::Ordered);
}
