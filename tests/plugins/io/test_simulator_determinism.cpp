// Same seed → byte-identical datasets, whatever the thread count; another seed → other data.
#include <cstring>
#include <filesystem>
#include <map>
#include <thread>

#include "algorithms/simulator/bvh.h"
#include "algorithms/simulator/geometry.h"
#include "algorithms/simulator/kinect.h"
#include "algorithms/simulator/object_library.h"
#include "algorithms/simulator/presets.h"
#include "algorithms/simulator/room.h"
#include "algorithms/simulator/scene.h"
#include "test_support.h"

using namespace homesight;
using namespace homesight::io::sim;
namespace fs = std::filesystem;

namespace {

// Relative path → contents of every file under `dir`, except the run record in .run/.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel.rfind(".run", 0) == 0) continue;
    files[rel] = test::read_file(e.path().string());
  }
  return files;
}

bool same_frame(const Frame& a, const Frame& b) {
  if (a.cloud->size() != b.cloud->size()) return false;
  return std::memcmp(a.cloud->points.data(), b.cloud->points.data(), a.cloud->size() * sizeof(pcl::PointXYZRGBA)) ==
             0 &&
         a.instance_labels == b.instance_labels && a.class_labels == b.class_labels;
}

}  // namespace

TEST_CASE("a sample renders to the same bytes on any thread, in any order") {
  SimConfig cfg;
  cfg.preset = "online";
  cfg.seed = 9;
  Simulation sim(cfg);
  Frame first, again, t1, t2;
  sim.render(7, first);
  sim.render(3, again);  // something else in between
  sim.render(7, again);
  CHECK(same_frame(first, again));
  std::thread a([&] { sim.render(7, t1); });
  std::thread b([&] { sim.render(7, t2); });
  a.join();
  b.join();
  CHECK(same_frame(first, t1));
  CHECK(same_frame(first, t2));
  // Another seed, another frame (noise at least).
  cfg.seed = 10;
  Simulation other(cfg);
  Frame f;
  other.render(7, f);
  CHECK_FALSE(same_frame(first, f));
}

TEST_CASE("homesight simulate writes byte-identical datasets with 1 and 2 threads") {
  struct Case {
    std::vector<std::string> args;
    std::size_t samples;
  };
  const Case cases[] = {
      {{"--preset", "offline", "--objects", "2", "--per-angle", "2", "--rgbd"}, 24},
      {{"--preset", "online", "--frames", "6"}, 6},
      {{"--preset", "segmentation", "--frames", "3"}, 3},
  };
  for (const Case& c : cases) {
    test::TempDir tmp("homesight-sim-determinism");
    std::map<std::string, std::string> runs[2];
    for (int threads : {1, 2}) {
      const std::string out = tmp / ("t" + std::to_string(threads));
      std::vector<std::string> args = {"simulate", "--out", out, "--seed", "4", "--threads", std::to_string(threads)};
      args.insert(args.end(), c.args.begin(), c.args.end());
      const auto r = test::run_cli(args);
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
      CHECK(r.out.find(std::to_string(c.samples) + " samples") != std::string::npos);
      runs[threads - 1] = snapshot(out);
    }
    INFO(c.args[1]);
    REQUIRE(runs[0].size() == runs[1].size());
    // index.jsonl, dataset.json, and per sample a PCD and two PNGs (four with --rgbd).
    const std::size_t per_sample = c.args.back() == "--rgbd" ? 5 : 3;
    CHECK(runs[0].size() >= 2 + per_sample * c.samples);
    for (const auto& [path, bytes] : runs[0]) {
      INFO(path);
      REQUIRE(runs[1].count(path));
      CHECK(runs[1][path] == bytes);
    }
  }
}

TEST_CASE("another seed gives another dataset") {
  test::TempDir tmp("homesight-sim-seed");
  std::map<std::string, std::string> runs[2];
  for (int seed : {1, 2}) {
    const std::string out = tmp / ("s" + std::to_string(seed));
    const auto r = test::run_cli(
        {"simulate", "--preset", "segmentation", "--frames", "2", "--out", out, "--seed", std::to_string(seed)});
    REQUIRE(r.exit_code == 0);
    runs[seed - 1] = snapshot(out);
  }
  REQUIRE(runs[0].count("cloud/s000.pcd"));
  CHECK(runs[0]["cloud/s000.pcd"] != runs[1]["cloud/s000.pcd"]);
}

TEST_CASE("view_seed: other noise and jitter in the same recording (room, light, object placement)") {
  auto render = [](long long seed, long long view_seed) {
    SimConfig cfg;
    cfg.preset = "offline";
    cfg.seed = std::uint64_t(seed);
    cfg.view_seed = view_seed;
    Simulation sim(cfg);
    Frame f;
    sim.render(4, f);
    return f;
  };
  const Frame base = render(1, -1);
  CHECK(same_frame(base, render(1, 1)));  // view_seed = seed is the default
  const Frame held_out = render(1, 2), other = render(2, -1);
  CHECK_FALSE(same_frame(base, held_out));
  // The camera looks at the object from the same side of the same placement (pose jitter is
  // 1.5° and 2 cm); another seed turns the object, and the camera with it.
  auto yaw = [](const Frame& f) {
    const Eigen::Vector3d z = f.camera_pose.rotation().col(2);
    return std::atan2(z.y(), z.x());
  };
  auto gap = [](double a, double b) { return std::abs(std::remainder(a - b, 2 * 3.14159265358979323846)); };
  CHECK(gap(yaw(base), yaw(held_out)) < 0.1);
  CHECK(gap(yaw(base), yaw(other)) > 0.2);
  CHECK((base.camera_pose.translation() - held_out.camera_pose.translation()).norm() < 0.15);
}
