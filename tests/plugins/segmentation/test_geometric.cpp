// segmentation.geometric: the composite node — its results on a scene with known truth, its
// agreement with the chain of nodes, and bad input and edge cases (no floor, no walls, an empty,
// all-NaN or unorganized cloud, one huge object): each is handled, with a fallback or a warning.
#include <set>

#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

void check_same(const Outcome& a, const Outcome& b) {
  REQUIRE(a.kept.size() == b.kept.size());
  REQUIRE(a.rejected.size() == b.rejected.size());
  for (std::size_t k = 0; k < a.kept.size(); ++k) {
    CHECK(a.kept[k].indices == b.kept[k].indices);
    CHECK((a.kept[k].centroid - b.kept[k].centroid).norm() < 1e-6f);
    CHECK(a.kept[k].bbox.x0 == b.kept[k].bbox.x0);
    CHECK(a.kept[k].bbox.y1 == b.kept[k].bbox.y1);
  }
  for (std::size_t k = 0; k < a.rejected.size(); ++k) CHECK(a.rejected[k].indices == b.rejected[k].indices);
  CHECK(a.plane.valid == b.plane.valid);
  CHECK((a.plane.coefficients - b.plane.coefficients).norm() < 1e-6f);
  CHECK(a.labels.width == b.labels.width);
  CHECK(a.labels.height == b.labels.height);
  CHECK(a.labels.labels == b.labels.labels);
}

}  // namespace

TEST_CASE("room scene: floor, wall and every box come out") {
  const Scene scene = room_scene();
  const Frame f = render(scene);
  const Outcome o = run_segmenter("segmentation.geometric", f, floor_plane(scene));
  MESSAGE("kept " << o.kept.size() << " rejected " << o.rejected.size());
  CHECK(o.kept.size() == 3);
  CHECK(o.plane.valid);
  CHECK(recall_of(f, o.labels, PixelClass::Floor, 1) > 0.97);
  CHECK(recall_of(f, o.labels, PixelClass::Wall, 2) > 0.95);
  // Objects lose their bottom floor_margin (3.5 cm) to the floor, by design (Algorithm 1): on
  // boxes 20-45 cm high that is 8-17% of their pixels.
  CHECK(recall_of(f, o.labels, PixelClass::Object, 3) > 0.88);
  // Each box is one candidate, and no candidate holds two boxes.
  std::set<int> owners;
  for (int b = 1; b <= 3; ++b) {
    std::map<int, std::size_t> votes;
    for (std::size_t k = 0; k < o.kept.size(); ++k)
      for (int i : o.kept[k].indices) votes[int(k)] += f.instance_labels[std::size_t(i)] == b;
    int best = -1;
    std::size_t most = 0;
    for (auto [k, n] : votes)
      if (n > most) most = n, best = k;
    CHECK(best >= 0);
    owners.insert(best);
  }
  CHECK(owners.size() == 3);
  for (const auto& s : o.kept) {
    CHECK(!s.bbox.empty());
    CHECK(s.centroid.z() > 1.0f);
    CHECK(s.point_count() > 100);
  }
}

TEST_CASE("the composite node and the chain of nodes agree") {
  SUBCASE("room scene") {
    const Scene scene = room_scene();
    const Frame f = render(scene);
    check_same(run_segmenter("segmentation.geometric", f, floor_plane(scene)), run_chain(f, floor_plane(scene)).out);
  }
  SUBCASE("room scene with holes and noise") {
    Scene scene = room_scene();
    scene.hole_fraction = 0.05;
    scene.noise = 0.003;
    const Frame f = render(scene);
    check_same(run_segmenter("segmentation.geometric", f, floor_plane(scene)), run_chain(f, floor_plane(scene)).out);
  }
  SUBCASE("non-default parameters reach both alike") {
    const Scene scene = room_scene();
    const Frame f = render(scene);
    const Outcome c = run_segmenter("segmentation.geometric", f, floor_plane(scene),
                                    "max_distance: 2.0\nmin_voxels: 300\nvoxel_size: 0.03");
    const Outcome ch = run_chain(f, floor_plane(scene),
                                 {{"distance_filter", "max_distance: 2.0"},
                                  {"reject", "min_voxels: 300"},
                                  {"voxel_grid", "voxel_size: 0.03"}})
                           .out;
    check_same(c, ch);
    CHECK(count_label(c.labels, 5) > 0);
  }
  SUBCASE("an odd normal window, and a floor band starting mid-way through a restart block") {
    // The composite streams normals over the band's rows only, the chain over every row: their
    // window sums must agree bit for bit whatever row the band starts at and whatever the window.
    Scene scene = room_scene();
    scene.noise = 0.003;
    const Frame f = render(scene);
    for (const char* smoothing : {"normal_smoothing: 7", "normal_smoothing: 4", "normal_smoothing: 1"}) {
      CAPTURE(smoothing);
      const Outcome c = run_segmenter("segmentation.geometric", f, floor_plane(scene), smoothing);
      check_same(c, run_chain(f, floor_plane(scene), {{"normals", smoothing}}).out);
    }
  }
  for (const char* name : {"milk_cartoon_all_small_clorox.pcd", "region_growing_rgb_tutorial.pcd"}) {
    SUBCASE(name) {
      auto f = load_real(name);
      if (!f) return;
      const Plane floor = auto_floor(*f);
      REQUIRE(floor.valid);
      check_same(run_segmenter("segmentation.geometric", *f, floor), run_chain(*f, floor).out);
    }
  }
}

// --- Bad input and edge cases, each for the composite node and the chain.

namespace {
bool warned(const Json& report, const std::string& text) {
  for (const auto& w : report["warnings"])
    if (w["message"].get<std::string>().find(text) != std::string::npos) return true;
  return false;
}
Json geometric_report(const Frame& f, const Plane& p) {
  NodeHarness h(registry(), "segmentation.geometric");
  h.input("frame", Value::make(f)).input("plane", Value::make(p));
  h.process();
  return h.node().report();
}
}  // namespace

TEST_CASE("no floor visible: the calibrated plane is used, and the report says so") {
  Scene s;
  s.pitch = -5.0 * M_PI / 180.0;  // looking up a little at a wall 1.5 m away: no floor in view,
  s.back_wall = 1.5;              // and the wall's top stays below the 2 m limit
  const Frame f = render(s);
  REQUIRE(count_label(LabelImage{640, 480, f.class_labels}, std::uint8_t(PixelClass::Floor)) == 0);
  const Outcome o = run_segmenter("segmentation.geometric", f, floor_plane(s));
  CHECK(o.plane.coefficients == floor_plane(s).coefficients);
  CHECK(warned(geometric_report(f, floor_plane(s)), "calibrated plane was used"));
  CHECK(recall_of(f, o.labels, PixelClass::Wall, 2) > 0.95);
  check_same(o, run_chain(f, floor_plane(s)).out);
}

TEST_CASE("no walls: nothing is labelled wall") {
  Scene s = room_scene();
  s.back_wall.reset();
  const Frame f = render(s);
  const Outcome o = run_segmenter("segmentation.geometric", f, floor_plane(s));
  CHECK(count_label(o.labels, 2) == 0);
  CHECK(o.kept.size() == 3);
  check_same(o, run_chain(f, floor_plane(s)).out);
}

TEST_CASE("an empty cloud: nothing found, nothing crashes") {
  const Frame f = cloud_frame({}, 0, 0);
  const Outcome o = run_segmenter("segmentation.geometric", f, floor_plane(Scene{}));
  CHECK(o.kept.empty());
  CHECK(o.rejected.empty());
  CHECK(o.labels.labels.empty());
  check_same(o, run_chain(f, floor_plane(Scene{})).out);
  CHECK(run_segmenter("segmentation.pcl_stock", f, floor_plane(Scene{})).kept.empty());
  CHECK(run_segmenter("segmentation.pcl_organized", f, floor_plane(Scene{})).kept.empty());
}

TEST_CASE("an all-NaN organized cloud: every pixel invalid") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pcl::PointXYZRGBA p;
  p.x = p.y = p.z = nan;
  const Frame f = cloud_frame(std::vector<pcl::PointXYZRGBA>(640 * 480, p), 640, 480);
  for (const char* type : {"segmentation.geometric", "segmentation.pcl_stock", "segmentation.pcl_organized"}) {
    INFO(std::string(type));
    const Outcome o = run_segmenter(type, f, floor_plane(Scene{}));
    CHECK(o.kept.empty());
    CHECK(o.labels.labels.size() == 640u * 480u);
    CHECK(count_label(o.labels, 0) == 640u * 480u);
  }
  check_same(run_segmenter("segmentation.geometric", f, floor_plane(Scene{})), run_chain(f, floor_plane(Scene{})).out);
}

TEST_CASE("an unorganized cloud: candidates without the border rule, and warnings") {
  const Scene s = room_scene();
  const Frame f = render(s);
  auto flat = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  std::vector<int> kept_pixels;
  for (std::size_t i = 0; i < f.cloud->size(); ++i)
    if (std::isfinite((*f.cloud)[i].z)) flat->push_back((*f.cloud)[i]), kept_pixels.push_back(int(i));
  Frame g;
  g.cloud = flat;
  const Outcome o = run_segmenter("segmentation.geometric", g, floor_plane(s));
  CHECK(o.kept.size() == 3);
  CHECK(o.labels.height == 1);
  CHECK(o.labels.width == int(flat->size()));
  const Json r = geometric_report(g, floor_plane(s));
  CHECK(warned(r, "border rule"));
  CHECK(warned(r, "unorganized cloud: no integral-image normals"));
  check_same(o, run_chain(g, floor_plane(s)).out);
  CHECK(run_segmenter("segmentation.pcl_stock", g, floor_plane(s)).kept.size() == 3);
  CHECK_THROWS_WITH_AS(run_segmenter("segmentation.pcl_organized", g, floor_plane(s)),
                       doctest::Contains("organized cloud"), Error);
}

TEST_CASE("a frame that is one huge object") {
  Scene s;
  s.pitch = 0.0;
  s.boxes.push_back({{-3.0, 0.0, 0.8}, {3.0, 3.0, 1.0}});  // a crate filling the view, 80 cm away
  const Frame f = render(s);
  SUBCASE("its flat face is a wall to Algorithm 2") {
    const Outcome o = run_segmenter("segmentation.geometric", f, floor_plane(s));
    CHECK(o.kept.empty());
    CHECK(recall_of(f, o.labels, PixelClass::Object, 2) > 0.95);
    check_same(o, run_chain(f, floor_plane(s)).out);
  }
  SUBCASE("without wall removal it is one candidate, rejected as too large") {
    const Outcome o = run_segmenter("segmentation.geometric", f, floor_plane(s), "wall_min_points: 100000000");
    CHECK(o.kept.empty());
    REQUIRE(o.rejected.size() >= 1);
    CHECK(o.rejected[0].point_count() > 100000);
    CHECK(count_label(o.labels, 3) == 0);
    CHECK(recall_of(f, o.labels, PixelClass::Object, 4) > 0.95);
    check_same(o, run_chain(f, floor_plane(s), {{"wall_removal", "wall_min_points: 100000000"}}).out);
  }
}

TEST_CASE("no floor known at all (auto found none): floor removal skipped, said so") {
  const Frame f = render(room_scene());
  const Outcome o = run_segmenter("segmentation.geometric", f, Plane{});
  CHECK_FALSE(o.plane.valid);
  CHECK(count_label(o.labels, 1) == 0);
  CHECK(warned(geometric_report(f, Plane{}), "no floor plane known"));
  check_same(o, run_chain(f, Plane{}).out);
}

TEST_CASE("every parameter default is Table 4.1's, cited in its doc") {
  const auto& c = registry().find_node("segmentation.geometric")->contract;
  const std::map<std::string, double> table = {
      {"max_distance", 3.0},       {"depth_change_factor", 0.02}, {"normal_smoothing", 10}, {"floor_band", 0.05},
      {"floor_normal_dot", 0.98},  {"floor_min_points", 25000},   {"floor_margin", 0.035},  {"max_height", 2.0},
      {"wall_threshold", 0.05},    {"wall_min_points", 50000},    {"wall_max_dot", 0.05},   {"voxel_size", 0.02},
      {"cluster_tolerance", 0.05}, {"min_voxels", 100},           {"max_voxels", 10000},    {"border_margin", 0.10}};
  for (const auto& [name, value] : table) {
    INFO(std::string(name));
    const ParamSpec* p = c.find_param(name);
    REQUIRE(p);
    CHECK(p->default_value.get<double>() == doctest::Approx(value));
    CHECK(p->doc.find("Table 4.1") != std::string::npos);
  }
  // The chain nodes declare the same parameters.
  for (const char* node :
       {"distance_filter", "normals", "floor_removal", "wall_removal", "voxel_grid", "cluster", "reject"})
    for (const auto& p : registry().find_node(std::string("segmentation.") + node)->contract.params()) {
      CAPTURE(p.name);
      const ParamSpec* q = c.find_param(p.name);
      REQUIRE(q);
      CHECK(q->default_value == p.default_value);
      CHECK(q->doc == p.doc);
    }
}
