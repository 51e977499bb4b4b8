// The plugin-authoring ladder (examples/authoring, docs/plugin-authoring.md): each step's node
// on hand-made inputs through NodeHarness, then each step's pipeline through `homesight run` on
// the simulator, and the `homesight inspect` listings the doc quotes against the real ones.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <fstream>
#include <sstream>

#include "homesight/components/metric.h"
#include "homesight/harness.h"
#include "homesight/runtime/plugin_loader.h"
#include "homesight/types/frame.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"
#include "homesight/types/segment.h"
#include "test_support.h"
#include "../../examples/authoring/src/algorithms/extents.h"

using namespace homesight;

namespace {

std::string plugin_dir() { return test::binary_dir() + "/lib/homesight/example-plugins"; }
std::string pipeline(const std::string& stem) {
  return test::source_dir() + "/examples/authoring/pipelines/" + stem + ".yaml";
}

// A registry with only the ladder plugin, loaded as `homesight --plugin-path` would load it.
Registry& ladder_registry() {
  static Registry r;
  static const PluginRecord rec = load_plugin_file(r, plugin_dir() + "/libhomesight_ladder.so");
  REQUIRE_MESSAGE(rec.loaded, rec.reason);
  return r;
}

// A frame of `rgb` points (one per colour, at x = 0.1 m steps, 1 m in front) and one segment of all.
struct Scene {
  Frame frame;
  Segments segments;
};
Scene scene(const std::vector<std::array<std::uint8_t, 3>>& rgb) {
  auto cloud = std::make_shared<Frame::Cloud>();
  Segment s;
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    pcl::PointXYZRGBA p;
    p.x = 0.1f * float(i);
    p.y = 0.0f;
    p.z = 1.0f;
    p.r = rgb[i][0], p.g = rgb[i][1], p.b = rgb[i][2], p.a = 255;
    cloud->push_back(p);
    s.indices.push_back(int(i));
  }
  Scene out;
  out.frame.cloud = cloud;
  out.segments = {s};
  return out;
}

Histogram hist(std::vector<float> bins) {
  Histogram h;
  h.bins = Eigen::Map<Eigen::VectorXf>(bins.data(), Eigen::Index(bins.size()));
  h.layout = {int(bins.size())};
  return h;
}

Json results(const std::string& run_dir) { return Json::parse(test::read_file(run_dir + "/results.json")); }

Json profile_row(const std::string& run_dir, const std::string& node) {
  for (const Json& row : Json::parse(test::read_file(run_dir + "/profile.json")))
    if (row["node"] == node) return row;
  FAIL("no profile row for " << node);
  return Json();
}

std::vector<Json> tap(const std::string& run_dir, const std::string& port) {
  std::ifstream in(run_dir + "/taps/" + port + ".jsonl");
  std::vector<Json> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(Json::parse(line));
  return rows;
}

test::CliResult run(const std::vector<std::string>& args) {
  std::vector<std::string> all{"--plugin-path", plugin_dir()};
  all.insert(all.end(), args.begin(), args.end());
  return test::run_cli(all);
}

}  // namespace

TEST_CASE("step 1: ladder.hue_histogram bins saturated points by hue and leaves grey ones out") {
  NodeHarness h(ladder_registry(), "ladder.hue_histogram", "bins: 6");
  // Red (0°) twice, green (120°), blue (240°), and a grey point that has no hue.
  Scene s = scene({{{255, 0, 0}}, {{200, 10, 10}}, {{0, 255, 0}}, {{0, 0, 255}}, {{128, 128, 128}}});
  h.input("frame", Value::make(s.frame)).input("segments", Value::make(s.segments));
  const auto out = h.process().get<Histograms>("histograms");
  REQUIRE(out.size() == 1);
  REQUIRE(out[0].bins.size() == 6);
  CHECK(out[0].bins[0] == doctest::Approx(0.5));
  CHECK(out[0].bins[2] == doctest::Approx(0.25));
  CHECK(out[0].bins[4] == doctest::Approx(0.25));
  CHECK(out[0].bins.sum() == doctest::Approx(1.0));

  // Nothing saturated: uniform, so every metric stays defined.
  Scene grey = scene({{{90, 90, 90}}});
  h.input("frame", Value::make(grey.frame)).input("segments", Value::make(grey.segments));
  const auto flat = h.process().get<Histograms>("histograms");
  CHECK(flat[0].bins.minCoeff() == doctest::Approx(1.0 / 6));

  CHECK_THROWS(NodeHarness(ladder_registry(), "ladder.hue_histogram", "bins: 1"));  // range 2 .. 360
}

TEST_CASE("step 2: the ladder_canberra metric is a registered component") {
  auto metric =
      std::dynamic_pointer_cast<DistanceMetric>(ladder_registry().create_component("metric", "ladder_canberra"));
  REQUIRE(metric);
  const Eigen::Vector3f a(0.5f, 0.5f, 0.0f), b(0.25f, 0.75f, 0.0f);
  // |0.25|/0.75 + |0.25|/1.25 + 0 (both empty).
  CHECK(metric->distance(a, b) == doctest::Approx(1.0 / 3 + 0.2));
  CHECK(metric->distance(a, a) == doctest::Approx(0.0));
  CHECK(metric->distance(a, b) == doctest::Approx(metric->distance(b, a)));
}

TEST_CASE("step 3: ladder.nearest_centroid streams its fit, answers the nearest mean, and keeps its state") {
  NodeHarness h(ladder_registry(), "ladder.nearest_centroid");
  auto sample = [&](const std::string& label, std::vector<float> bins) {
    TrainingSample s = h.training_sample(SampleInfo{});
    Frame f;
    f.object_label = label;
    s.inputs.add(s.inputs.slot("histograms"), Value::make(Histograms{hist(std::move(bins))}));
    s.inputs.add(s.inputs.slot("frame"), Value::make(f));
    return s;
  };
  h.fit({sample("cup", {0.9f, 0.1f, 0.0f}), sample("cup", {0.7f, 0.3f, 0.0f}), sample("box", {0.0f, 0.2f, 0.8f}),
         sample("", {0.3f, 0.3f, 0.4f})});
  CHECK(h.node().fit_report()["training_histograms"] == 3);
  CHECK(h.node().fit_report()["unlabelled_views"] == 1);

  auto answer = [](NodeHarness& n, std::vector<float> bins) {
    n.input("histograms", Value::make(Histograms{hist(std::move(bins))})).input("frame", Value::make(Frame{}));
    const Scores s = n.process().get<ScoresList>("scores").at(0);
    const auto best = s.best();
    return best.size() == 1 ? best[0] : std::string();
  };
  CHECK(answer(h, {0.8f, 0.2f, 0.0f}) == "cup");
  CHECK(answer(h, {0.1f, 0.1f, 0.8f}) == "box");

  // The state alone makes the same classifier.
  std::ostringstream state;
  h.node().save_state(state);
  NodeHarness loaded(ladder_registry(), "ladder.nearest_centroid");
  std::istringstream in(state.str());
  loaded.node().load_state(in);
  CHECK(answer(loaded, {0.8f, 0.2f, 0.0f}) == "cup");
  CHECK(answer(loaded, {0.1f, 0.1f, 0.8f}) == "box");
  CHECK(loaded.node().report()["labels"] == 2);
  std::istringstream junk("not a state");
  CHECK_THROWS(loaded.node().load_state(junk));

  // max_distance: farther than it is unknown.
  NodeHarness strict(ladder_registry(), "ladder.nearest_centroid", "max_distance: 0.01");
  std::istringstream again(state.str());
  strict.node().load_state(again);
  CHECK(answer(strict, {0.8f, 0.2f, 0.0f}) == "cup");
  CHECK(answer(strict, {0.5f, 0.5f, 0.0f}).empty());  // 0.66 from the cups' mean
}

TEST_CASE("step 4: ladder.Extents round-trips through its binary form; size_filter keeps plausible sizes") {
  const TypeOps* ops = ladder_registry().find_type("ladder.Extents");
  REQUIRE(ops);
  REQUIRE(ops->write);
  REQUIRE(ops->read);
  NodeHarness extent(ladder_registry(), "ladder.extent");
  Scene s = scene({{{255, 0, 0}}, {{255, 0, 0}}, {{255, 0, 0}}, {{255, 0, 0}}});  // 0.3 m along x
  extent.input("frame", Value::make(s.frame)).input("segments", Value::make(s.segments));
  const Value made = extent.process().get("extents");
  REQUIRE(made.get<ladder::Extents>().size() == 1);
  CHECK(made.get<ladder::Extents>()[0].x == doctest::Approx(0.3));
  CHECK(made.get<ladder::Extents>()[0].z == doctest::Approx(0.0));

  std::stringstream bytes;
  ops->write(made, bytes);
  const Value back = ops->read(bytes);
  REQUIRE(back.is<ladder::Extents>());
  CHECK(back.get<ladder::Extents>()[0].x == made.get<ladder::Extents>()[0].x);
  CHECK(ops->to_json(back)[0]["x"].get<double>() == doctest::Approx(0.3));
  std::stringstream truncated(bytes.str().substr(0, 10));
  CHECK_THROWS(ops->read(truncated));

  NodeHarness filter(ladder_registry(), "ladder.size_filter", "max_size: 0.2");
  filter.input("segments", Value::make(s.segments)).input("extents", made);
  CHECK(filter.process().get<Segments>("segments").empty());
  CHECK(filter.node().report()["dropped"] == 1);
}

// --- The pipelines, through `homesight run --plugin-path`, on the simulator.

TEST_CASE("step 1 pipeline: one normalised 16-bin hue histogram per simulated view") {
  test::TempDir tmp("homesight-ladder");
  const auto r = run({"run", pipeline("step1_hue"), "--out", tmp / "run", "--no-cache", "--tap", "hue.histograms"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const Json res = results(tmp / "run");
  CHECK(res["samples"] == 18);  // 3 objects x 6 angles x 1 view
  CHECK(res["failed"] == 0);
  const auto rows = tap(tmp / "run", "hue.histograms");
  REQUIRE(rows.size() >= 17);  // a view whose object is hidden may give no segment
  for (const Json& row : rows) {
    CHECK(row["type"] == "Histograms");
    double sum = 0;
    for (const Json& b : row["value"]["bins"]) sum += b.get<double>();
    CHECK(row["value"]["bins"].size() == 16);
    CHECK(sum == doctest::Approx(1.0).epsilon(1e-4));
  }
}

TEST_CASE("steps 2 and 3 pipeline: the nearest hue mean under ladder_canberra recognises held-out views") {
  test::TempDir tmp("homesight-ladder");
  const std::string cache = tmp / "cache";
  const auto r = run({"run", pipeline("step3_classify"), "--out", tmp / "run", "--cache", cache});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const Json res = results(tmp / "run");
  CHECK(res["samples"] == 24);  // 4 objects x 6 angles x 1 held-out view
  const Json& classify = res["nodes"]["classify"];
  CHECK(classify["labels"] == 4);
  CHECK(classify["training_histograms"].get<int>() >= 44);  // 48 training views
  CHECK(classify["unknown"] == 0);
  // Chance is 0.25; colour tells these four objects apart.
  CHECK(res["nodes"]["rec"]["recall"].get<double>() >= 0.75);
  CHECK(profile_row(tmp / "run", "classify")["state"] == "fit");

  // Again: the state comes from the cache (the training set is not rendered), same answers.
  const auto again = run({"run", pipeline("step3_classify"), "--out", tmp / "again", "--cache", cache});
  REQUIRE_MESSAGE(again.exit_code == 0, again.err);
  CHECK(profile_row(tmp / "again", "classify")["state"] == "cache");
  CHECK(profile_row(tmp / "again", "train")["calls"] == 0);
  CHECK(results(tmp / "again")["nodes"]["rec"]["recall"] == res["nodes"]["rec"]["recall"]);

  // max_distance near 0: nothing is near enough, every candidate is unknown.
  const auto strict = run({"run", pipeline("step3_classify"), "--out", tmp / "strict", "--cache", cache, "--set",
                           "classify.max_distance=1e-9"});
  REQUIRE_MESSAGE(strict.exit_code == 0, strict.err);
  const Json sc = results(tmp / "strict")["nodes"]["classify"];
  CHECK(sc["unknown"] == sc["candidates"]);
  // Every parameter is in the state key, those the fit does not read too: a new key, a new fit.
  CHECK(profile_row(tmp / "strict", "classify")["state"] == "fit");

  // The component serves the framework's own classifiers.knn as well.
  const std::string knn = tmp / "knn.yaml";
  test::write_file(knn, test::read_file(pipeline("step3_classify")) +
                            "  knn: {type: classifiers.knn, params: {metric: ladder_canberra},\n"
                            "        inputs: {histograms: hue.histograms, frame: source.frame}}\n");
  const auto v = run({"validate", knn});
  CHECK_MESSAGE(v.exit_code == 0, v.err);
  test::write_file(knn, test::read_file(pipeline("step3_classify")) +
                            "  knn: {type: classifiers.knn, params: {metric: ladder_canbera},\n"
                            "        inputs: {histograms: hue.histograms, frame: source.frame}}\n");
  const auto bad = run({"validate", knn});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("did you mean 'ladder_canberra'") != std::string::npos);
}

TEST_CASE("step 4 pipeline: ladder.Extents is cached between runs and read by ladder.size_filter") {
  test::TempDir tmp("homesight-ladder");
  const std::string cache = tmp / "cache";
  const std::vector<std::string> common{"run", pipeline("step4_extent"), "--cache", cache, "--tap", "extent.extents"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = common;
    a.insert(a.end(), extra.begin(), extra.end());
    return run(a);
  };
  const auto first = with({"--out", tmp / "first"});
  REQUIRE_MESSAGE(first.exit_code == 0, first.err);
  const Json res = results(tmp / "first");
  const auto rows = tap(tmp / "first", "extent.extents");
  REQUIRE(rows.size() >= 17);
  for (const Json& row : rows) {
    CHECK(row["type"] == "ladder.Extents");
    for (const char* axis : {"x", "y", "z"}) {
      CHECK(row["value"][axis].get<double>() > 0.0);
      CHECK(row["value"][axis].get<double>() < 2.5);  // the library's objects, in metres
    }
  }
  const Json filter = res["nodes"]["filter"];
  CHECK(filter["kept"] == rows.size());
  CHECK(filter["dropped"] == 0);
  CHECK(profile_row(tmp / "first", "extent")["cache_hits"] == 0);

  // Second run: every extent comes from the cache, read back by the type's binary form.
  const auto second = with({"--out", tmp / "second"});
  REQUIRE_MESSAGE(second.exit_code == 0, second.err);
  CHECK(profile_row(tmp / "second", "extent")["cache_hits"] == res["samples"]);
  CHECK(profile_row(tmp / "second", "extent")["calls"] == 0);
  CHECK(test::read_file(tmp / "second/taps/extent.extents.jsonl") ==
        test::read_file(tmp / "first/taps/extent.extents.jsonl"));
  CHECK(results(tmp / "second")["nodes"]["filter"] == filter);
  // Without the tap (which makes ladder.extent a root, evaluated before the segmentation the
  // filter also reads), every node's report equals the first run's.
  const auto third = run({"run", pipeline("step4_extent"), "--cache", cache, "--out", tmp / "third"});
  REQUIRE_MESSAGE(third.exit_code == 0, third.err);
  CHECK(profile_row(tmp / "third", "extent")["cache_hits"] == res["samples"]);
  CHECK(results(tmp / "third")["nodes"] == res["nodes"]);

  // A 1 cm limit drops every candidate; the extents still come from the cache.
  const auto tiny = with({"--out", tmp / "tiny", "--set", "filter.max_size=0.01"});
  REQUIRE_MESSAGE(tiny.exit_code == 0, tiny.err);
  CHECK(results(tmp / "tiny")["nodes"]["filter"]["kept"] == 0);
  CHECK(results(tmp / "tiny")["nodes"]["filter"]["dropped"] == rows.size());
  CHECK(profile_row(tmp / "tiny", "extent")["calls"] == 0);
}

// docs/plugin-authoring.md quotes `homesight inspect` for each step: the quotes are the output.
TEST_CASE("docs/plugin-authoring.md: every quoted `homesight inspect` listing is what inspect prints") {
  const std::string doc = test::read_file(test::source_dir() + "/docs/plugin-authoring.md");
  REQUIRE(!doc.empty());
  const std::string marker = "$ homesight --plugin-path build/lib/homesight/example-plugins inspect ";
  std::size_t quoted = 0;
  for (std::size_t at = doc.find(marker); at != std::string::npos; at = doc.find(marker, at + 1)) {
    const std::size_t eol = doc.find('\n', at);
    const std::string type = doc.substr(at + marker.size(), eol - at - marker.size());
    const std::size_t end = doc.find("```", eol);
    REQUIRE(end != std::string::npos);
    const std::string shown = doc.substr(eol + 1, end - eol - 1);
    const auto r = run({"inspect", type});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    auto trimmed = [](std::string t) { return t.erase(t.find_last_not_of('\n') + 1); };
    CHECK_MESSAGE(trimmed(r.out) == trimmed(shown), "inspect " << type << " printed:\n" << r.out);
    ++quoted;
  }
  CHECK(quoted == 5);  // the four nodes' steps and the component
}
