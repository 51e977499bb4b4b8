// segmentation.calibrate_floor (thesis §4.3.1): fit on calibration frames, a given plane, and
// the `auto` floor of scans with unknown mounting.
#include <sstream>

#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

double angle_between(const Eigen::Vector4f& a, const Eigen::Vector4f& b) {
  return std::acos(std::min(1.0f, a.head<3>().normalized().dot(b.head<3>().normalized())));
}

NodeHarness fitted(const std::vector<Frame>& frames, const std::string& params = "mode: fit") {
  NodeHarness h(registry(), "segmentation.calibrate_floor", params);
  std::vector<TrainingSample> samples;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    SampleInfo info;
    info.id = "calib" + std::to_string(k);
    TrainingSample t = h.training_sample(info);
    t.inputs.set("frame", Value::make(frames[k]));
    samples.push_back(std::move(t));
  }
  h.fit(samples);
  return h;
}

}  // namespace

TEST_CASE("fit: RANSAC over bare-floor frames finds the mounting's floor plane") {
  Scene s;
  s.noise = 0.004;
  std::vector<Frame> frames;
  for (unsigned k = 0; k < 3; ++k) {
    s.seed = 11 + k;
    frames.push_back(render(s));
  }
  NodeHarness h = fitted(frames);
  h.input("frame", Value::make(frames[0]));
  const Plane p = h.process().get<Plane>("plane");
  CHECK(p.valid);
  const Plane truth = floor_plane(s);
  CHECK(angle_between(p.coefficients, truth.coefficients) < 0.01);
  CHECK(p.coefficients[3] == doctest::Approx(1.0).epsilon(0.02));

  SUBCASE("the state round-trips as YAML, and is written as floor_plane.yaml") {
    std::ostringstream os;
    h.node().save_state(os);
    CHECK(os.str().find("floor_plane: [") != std::string::npos);
    NodeHarness again(registry(), "segmentation.calibrate_floor", "mode: fit");
    std::istringstream is(os.str());
    again.node().load_state(is);
    again.input("frame", Value::make(frames[0]));
    const Plane q = again.process().get<Plane>("plane");
    CHECK((q.coefficients - p.coefficients).norm() < 1e-6f);
    test::TempDir dir("homesight-seg-calib");
    h.node().write_artifacts(dir.path());
    CHECK(test::read_file(dir / "floor_plane.yaml") == os.str());
  }
}

TEST_CASE("fit: frames without a floor or without points are refused clearly") {
  Scene wall_only;
  wall_only.floor = false;
  wall_only.back_wall = 2.0;
  CHECK_THROWS_WITH_AS(fitted({render(wall_only)}), doctest::Contains("floor calibration failed"), Error);
  CHECK_THROWS_WITH_AS(fitted({}), doctest::Contains("needs calibration frames"), Error);
  NodeHarness h(registry(), "segmentation.calibrate_floor", "mode: fit");
  h.input("frame", Value::make(render(Scene{})));
  CHECK_THROWS_WITH_AS(h.process(), doctest::Contains("not calibrated"), Error);
}

TEST_CASE("given: the coefficients are used, normalised and turned towards the camera") {
  auto p = run_node("segmentation.calibrate_floor", {{"frame", Value::make(render(Scene{}))}},
                    "mode: given\ncoefficients: [0, 2, 0, -2]")
               .get<Plane>("plane");
  CHECK(p.valid);
  CHECK((p.coefficients - Eigen::Vector4f(0, -1, 0, 1)).norm() < 1e-6f);
  CHECK_THROWS_WITH_AS(NodeHarness(registry(), "segmentation.calibrate_floor", "mode: given"),
                       doctest::Contains("coefficients"), Error);
  CHECK_THROWS_WITH_AS(
      NodeHarness(registry(), "segmentation.calibrate_floor", "mode: given\ncoefficients: [0, 0, 0, 1]"),
      doctest::Contains("non-zero normal"), Error);
  CHECK_THROWS_WITH_AS(
      NodeHarness(registry(), "segmentation.calibrate_floor", "mode: auto\ncoefficients: [0, 1, 0, 1]"),
      doctest::Contains("only read in mode 'given'"), Error);
  CHECK_THROWS_AS(NodeHarness(registry(), "segmentation.calibrate_floor", "mode: guess"), ConfigErrors);
}

TEST_CASE("auto: the floor of the room scene, not its wall or box tops") {
  const Scene s = room_scene();
  const Plane p = auto_floor(render(s));
  REQUIRE(p.valid);
  CHECK(angle_between(p.coefficients, floor_plane(s).coefficients) < 0.01);
  CHECK(p.coefficients[3] == doctest::Approx(1.0).epsilon(0.01));
}

TEST_CASE("auto: the lowest of comparable horizontal planes — a big table top loses to the floor") {
  Scene s;
  s.pitch = 35.0 * M_PI / 180.0;
  s.boxes.push_back({{-0.7, 0.0, 0.9}, {0.7, 0.45, 1.7}});  // a low wide table block
  const Plane p = auto_floor(render(s));
  REQUIRE(p.valid);
  CHECK(p.coefficients[3] == doctest::Approx(1.0).epsilon(0.02));
}

TEST_CASE("auto: no floor in the frame gives an invalid plane and a warning") {
  Scene s;
  s.floor = false;
  s.back_wall = 2.0;
  NodeHarness h(registry(), "segmentation.calibrate_floor", "mode: auto");
  h.input("frame", Value::make(render(s)));
  CHECK_FALSE(h.process().get<Plane>("plane").valid);
  h.input("frame", Value::make(cloud_frame({}, 0, 0)));
  CHECK_FALSE(h.process().get<Plane>("plane").valid);
  const Json r = h.node().report();
  CHECK(r["frames"] == 2);
  CHECK(r["warnings"].size() == 2);
}

TEST_CASE("auto on the real scans: the carpet, lowest of the horizontal planes") {
  struct Expect {
    const char* name;
    float height;  // camera above the floor, from a RANSAC over the whole scan
  };
  for (const Expect e :
       {Expect{"milk_cartoon_all_small_clorox.pcd", 0.47f}, Expect{"region_growing_rgb_tutorial.pcd", 0.80f}}) {
    INFO(std::string(e.name));
    auto f = load_real(e.name);
    if (!f) continue;
    const Plane p = auto_floor(*f);
    REQUIRE(p.valid);
    CHECK(p.coefficients[3] == doctest::Approx(e.height).epsilon(0.05));
    CHECK(p.coefficients[1] < -0.7f);  // normal up: −y in the optical frame
  }
}
