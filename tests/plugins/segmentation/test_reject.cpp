// segmentation.reject (thesis §4.3.6): size and border rules, full-resolution restore, labels.
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

struct Rejected {
  Segments kept, rejected;
  LabelImage labels;
  Json report;
};

// The chain up to the clusters, then reject with `params`.
Rejected reject(const Frame& f, const Plane& floor, const std::string& params = "") {
  ChainStages st = run_chain(f, floor);
  NodeHarness h(registry(), "segmentation.reject", params);
  h.input("frame", Value::make(f))
      .input("voxels", Value::make(st.voxels))
      .input("clusters", Value::make(st.clusters))
      .input("in_range", Value::make(st.in_range))
      .input("floor", Value::make(st.floor))
      .input("walls", Value::make(st.walls));
  auto out = h.process();
  return {out.get<Segments>("segments"), out.get<Segments>("rejected"), out.get<LabelImage>("labels"),
          h.node().report()};
}

}  // namespace

TEST_CASE("candidates cut by the image border are rejected; the border distance is metric") {
  Scene s = room_scene();
  s.boxes.push_back({{-1.6, 0.0, 1.8}, {-1.1, 0.4, 2.1}});  // partly out of view on the left
  const Frame f = render(s);
  const Rejected r = reject(f, floor_plane(s));
  CHECK(r.kept.size() == 3);
  REQUIRE(r.rejected.size() >= 1);
  bool cut_rejected = false;
  for (const auto& seg : r.rejected) cut_rejected |= seg.bbox.x0 == 0;
  CHECK(cut_rejected);
  // With no margin, the same candidate passes: the rule is the distance to the frustum's sides.
  const Rejected none = reject(f, floor_plane(s), "border_margin: 0.0");
  CHECK(none.kept.size() == 4);
}

TEST_CASE("the voxel-count rule, and full resolution through the voxel index") {
  const Scene s = room_scene();
  const Frame f = render(s);
  const Rejected all = reject(f, floor_plane(s), "max_voxels: 100000");
  const Rejected few = reject(f, floor_plane(s), "min_voxels: 1000000");
  CHECK(few.kept.empty());
  CHECK(few.rejected.size() == all.kept.size() + all.rejected.size());
  // Candidates are full resolution: every object pixel of a box is in its candidate.
  std::size_t object_pixels = 0, covered = 0;
  for (std::size_t i = 0; i < f.class_labels.size(); ++i)
    object_pixels += f.class_labels[i] == std::uint8_t(PixelClass::Object);
  for (const auto& seg : all.kept) {
    CHECK(std::is_sorted(seg.indices.begin(), seg.indices.end()));
    for (int i : seg.indices) covered += f.class_labels[std::size_t(i)] == std::uint8_t(PixelClass::Object);
  }
  CHECK(covered > object_pixels * 88 / 100);  // the boxes' bottom 3.5 cm is floor (Algorithm 1)
}

TEST_CASE("the label image paints every stage") {
  Scene s = room_scene();
  s.back_wall.reset();  // the floor runs on beyond 3 m
  s.side_wall = -0.7;   // a wall on the left
  const Frame f = render(s);
  const Rejected r = reject(f, floor_plane(s));
  CHECK(r.labels.width == 640);
  CHECK(r.labels.height == 480);
  for (std::uint8_t code : {1, 2, 3, 5}) CHECK(count_label(r.labels, code) > 1000);
  for (std::size_t i = 0; i < r.labels.labels.size(); ++i)
    if (!std::isfinite((*f.cloud)[i].z)) CHECK(r.labels.labels[i] == 0);
}

TEST_CASE("unorganized clouds skip the border rule, with a warning in the report") {
  Scene s = room_scene();
  Frame f = render(s);
  auto flat = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(*f.cloud);
  flat->width = std::uint32_t(flat->size());
  flat->height = 1;
  Frame g = f;
  g.cloud = flat;
  const Rejected r = reject(g, floor_plane(s));
  CHECK(r.kept.size() >= 3);
  bool warned = false;
  for (const auto& w : r.report["warnings"])
    warned |= w["message"].get<std::string>().find("border rule") != std::string::npos;
  CHECK(warned);
  for (const auto& seg : r.kept) CHECK(seg.bbox.empty());
}

TEST_CASE("clusters naming voxels that do not exist are refused") {
  const Frame f = render(Scene{});
  Segments clusters(1);
  clusters[0].indices = {3};
  CHECK_THROWS_WITH_AS(
      run_node("segmentation.reject",
               {{"frame", Value::make(f)}, {"voxels", Value::make(Segments{})}, {"clusters", Value::make(clusters)}}),
      doctest::Contains("names voxel 3"), Error);
}
