// io.dataset reads back exactly what homesight simulate / io.dataset_writer wrote, and its
// filters (objects, angles, distance range, frame range) keep the right samples.
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "homesight/harness.h"
#include "test_dataset_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

void simulate(const std::string& out, const std::vector<std::string>& extra, int seed = 6) {
  std::vector<std::string> args = {"simulate", "--out", out, "--seed", std::to_string(seed)};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = test::run_cli(args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
}

bool same_point(const pcl::PointXYZRGBA& a, const pcl::PointXYZRGBA& b) {
  auto eq = [](float x, float y) { return (std::isnan(x) && std::isnan(y)) || x == y; };
  return eq(a.x, b.x) && eq(a.y, b.y) && eq(a.z, b.z) && a.rgba == b.rgba;
}

std::vector<Json> index_lines(const std::string& dir) {
  std::vector<Json> lines;
  std::istringstream in(test::read_file(dir + "/index.jsonl"));
  std::string text;
  while (std::getline(in, text)) lines.push_back(Json::parse(text));
  return lines;
}

std::vector<std::string> ids(const test::Source& s) {
  std::vector<std::string> out;
  for (const auto& x : s.samples) out.push_back(x.id);
  return out;
}

}  // namespace

TEST_CASE("io.dataset reads back what homesight simulate wrote, bit for bit") {
  test::TempDir tmp("homesight-dataset");
  const std::string dir = tmp / "offline";
  simulate(dir, {"--preset", "offline", "--objects", "2", "--per-angle", "2", "--rgbd"});
  CHECK(fs::exists(dir + "/dataset.json"));
  CHECK(fs::exists(dir + "/intrinsics.yaml"));
  const Json info = Json::parse(test::read_file(dir + "/dataset.json"));
  CHECK(info["format"] == "homesight-dataset");
  CHECK(info["samples"] == 24);
  CHECK(info["preset"] == "offline");

  const auto lines = index_lines(dir);
  REQUIRE(lines.size() == 24);
  for (std::size_t i = 0; i < lines.size(); ++i) CHECK(lines[i]["index"] == i);  // in sample order

  auto sim = test::make_source("io.simulator", {{"preset", "offline"}, {"seed", 6}, {"objects", 2}, {"per_angle", 2}});
  auto data = test::make_source("io.dataset", {{"path", dir}});
  REQUIRE(data.samples.size() == 24);
  REQUIRE(ids(data) == ids(sim));
  for (std::size_t i : {0u, 7u, 23u}) {
    const Frame a = sim.frame(sim.samples[i]);
    const Frame b = data.frame(data.samples[i]);
    REQUIRE(b.cloud);
    REQUIRE(b.cloud->width == 640);
    REQUIRE(b.cloud->height == 480);
    std::size_t different = 0;
    for (std::size_t k = 0; k < a.cloud->size(); ++k) different += !same_point(a.cloud->points[k], b.cloud->points[k]);
    CHECK(different == 0);
    CHECK(a.instance_labels == b.instance_labels);
    CHECK(a.class_labels == b.class_labels);
    CHECK(b.has_pose);
    CHECK(b.camera_pose.matrix().isApprox(a.camera_pose.matrix(), 1e-12));
    CHECK(b.object_id == a.object_id);
    CHECK(b.object_label == a.object_label);
    CHECK(b.viewing_angle == doctest::Approx(a.viewing_angle));
    CHECK(b.distance == doctest::Approx(a.distance));
    CHECK(b.intrinsics.fx == 525.0);
    // The metadata travels with the sample.
    CHECK(data.samples[i].meta["meta"]["angle_index"] == sim.samples[i].meta["angle_index"]);
    CHECK(fs::exists(dir + "/" + lines[i]["color"].get<std::string>()));
    CHECK(fs::exists(dir + "/" + lines[i]["depth"].get<std::string>()));
  }
}

TEST_CASE("io.dataset filters by object, angle, distance and frame range") {
  test::TempDir tmp("homesight-dataset-filters");
  const std::string dir = tmp / "offline";
  simulate(dir, {"--preset", "offline", "--objects", "2", "--per-angle", "3"});
  const auto lines = index_lines(dir);
  REQUIRE(lines.size() == 36);
  const int first_object = lines.front()["object_id"], second_object = lines.back()["object_id"];
  const std::string second_name = lines.back()["object_label"];
  REQUIRE(first_object != second_object);

  SUBCASE("objects, by id or by name") {
    auto by_id = test::make_source("io.dataset", {{"path", dir}, {"objects", {second_object}}});
    CHECK(by_id.samples.size() == 18);
    for (const auto& s : by_id.samples) CHECK(s.meta["object_id"] == second_object);
    auto by_name = test::make_source("io.dataset", {{"path", dir}, {"objects", {second_name}}});
    CHECK(ids(by_name) == ids(by_id));
  }
  SUBCASE("angles") {
    auto s = test::make_source("io.dataset", {{"path", dir}, {"angles", {0, 3}}});
    CHECK(s.samples.size() == 2 * 2 * 3);
    for (const auto& x : s.samples) {
      const int a = x.meta["meta"]["angle_index"];
      CHECK((a == 0 || a == 3));
    }
  }
  SUBCASE("distance range") {
    auto s = test::make_source("io.dataset", {{"path", dir}, {"min_distance", 2.0}, {"max_distance", 3.2}});
    std::size_t expected = 0;
    for (const auto& l : lines) expected += l["distance"] >= 2.0 && l["distance"] <= 3.2;
    CHECK(expected > 0);
    CHECK(expected < lines.size());
    CHECK(s.samples.size() == expected);
    for (const auto& x : s.samples) {
      CHECK(x.meta["distance"].get<double>() >= 2.0);
      CHECK(x.meta["distance"].get<double>() <= 3.2);
    }
  }
  SUBCASE("frame range (position in the index when there are no view numbers)") {
    auto s = test::make_source("io.dataset", {{"path", dir}, {"first_frame", 5}, {"last_frame", 9}});
    REQUIRE(s.samples.size() == 5);
    CHECK(s.samples.front().id == lines[5]["id"]);
    CHECK(s.samples.back().id == lines[9]["id"]);
  }
}

TEST_CASE("io.dataset on an online run: frame range by view, objects by visibility") {
  test::TempDir tmp("homesight-dataset-online");
  const std::string dir = tmp / "online";
  // Seed 1: the robot starts facing the sofa, so the first frames show objects (with seed 6 it
  // drives past an empty stretch of wall first).
  simulate(dir, {"--preset", "online", "--frames", "8"}, 1);
  auto all = test::make_source("io.dataset", {{"path", dir}});
  REQUIRE(all.samples.size() == 8);
  CHECK(all.samples[3].view == 3);
  CHECK(all.samples[3].sequence == "online_s1");
  auto range = test::make_source("io.dataset", {{"path", dir}, {"first_frame", 2}, {"last_frame", 4}});
  REQUIRE(range.samples.size() == 3);
  CHECK(range.samples[0].view == 2);
  // The object seen most over the run: every frame kept must show it.
  std::map<int, int> seen;
  for (const auto& s : all.samples) {
    if (!s.meta.contains("instances")) continue;  // nothing in view
    for (auto it = s.meta["instances"].begin(); it != s.meta["instances"].end(); ++it) ++seen[std::stoi(it.key()) - 1];
  }
  REQUIRE(!seen.empty());
  const int object =
      std::max_element(seen.begin(), seen.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
  auto filtered = test::make_source("io.dataset", {{"path", dir}, {"objects", {object}}});
  CHECK(static_cast<int>(filtered.samples.size()) == seen[object]);
  for (const auto& s : filtered.samples) {
    const Frame f = filtered.frame(s);
    CHECK(std::count(f.instance_labels.begin(), f.instance_labels.end(), object + 1) > 0);
    CHECK(f.has_pose);
  }
}

TEST_CASE("io.dataset_writer writes what it is given, index in sample order") {
  test::TempDir tmp("homesight-dataset-writer");
  auto sim = test::make_source("io.simulator", {{"preset", "segmentation"}, {"frames", 3}});
  {
    NodeHarness writer(test::plugin_registry(), "io.dataset_writer", "path: " + tmp.path());
    // Out of order, as parallel workers would finish.
    for (std::size_t i : {2u, 0u, 1u}) {
      SampleInfo s = sim.samples[i];
      s.index = i;
      writer.sample(s).input("frame", Value::make(sim.frame(sim.samples[i])));
      writer.process();
    }
    writer.node().write_artifacts(tmp / "artifacts");
  }
  const auto lines = index_lines(tmp.path());
  REQUIRE(lines.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) CHECK(lines[i]["id"] == sim.samples[i].id);
  auto back = test::make_source("io.dataset", {{"path", tmp.path()}});
  REQUIRE(back.samples.size() == 3);
  const Frame f = back.frame(back.samples[1]);
  CHECK(f.class_labels.size() == 640u * 480u);
  std::set<int> classes(f.class_labels.begin(), f.class_labels.end());
  CHECK(classes.count(1));  // floor
  CHECK(classes.count(3));  // objects
}
