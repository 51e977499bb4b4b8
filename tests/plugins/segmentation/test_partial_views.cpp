// segmentation.partial_views: while fitting, each candidate is followed by its parts as the
// image's left / right / top / bottom border would cut it (kept fraction of the bounding box),
// with part_of, centroid and box of their own; small parts are not made; in the run the
// segments pass unchanged unless phase is always; bad parameters are config errors.
#include <functional>

#include "homesight/error.h"
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

constexpr int W = 20, H = 10;

// A 20x10 organized frame, point (u, v) at (0.01 u, 0.01 v, 2) m.
Frame plane_frame() {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(W, H);
  Frame f;
  f.intrinsics.width = W, f.intrinsics.height = H;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      auto& p = (*cloud)(u, v);
      p.x = 0.01f * float(u), p.y = 0.01f * float(v), p.z = 2.0f;
    }
  f.cloud = cloud;
  return f;
}

// The candidate u in [4, 14), v in [2, 8): 10 x 6 pixels.
Segment block() {
  Segment s;
  for (int v = 2; v < 8; ++v)
    for (int u = 4; u < 14; ++u) s.indices.push_back(v * W + u);
  s.bbox = BoundingBox{4, 2, 13, 7};
  s.centroid = Eigen::Vector3f(0.085f, 0.045f, 2.0f);
  return s;
}

Segments run(const std::string& params, bool fitting, Segments in = {block()}) {
  NodeHarness h(registry(), "segmentation.partial_views", params);
  h.input("frame", Value::make(plane_frame())).input("segments", Value::make(std::move(in)));
  h.fitting(fitting);
  return h.process().get<Segments>("segments");
}

}  // namespace

TEST_CASE("segmentation.partial_views: each side cuts the kept fraction of the box, parts name their candidate") {
  const Segments s = run("keep: [0.5]\nsides: [left, right, top, bottom]\nmin_points: 1", true);
  REQUIRE(s.size() == 5);
  CHECK(s[0].part_of == -1);
  CHECK(s[0].indices == block().indices);
  // The left border cut away the left half: u in [9, 14) remain.
  const Segment& left = s[1];
  CHECK(left.part_of == 0);
  CHECK(left.indices.size() == 30);
  CHECK(left.bbox.x0 == 9);
  CHECK(left.bbox.x1 == 13);
  CHECK(left.bbox.y0 == 2);
  CHECK(left.bbox.y1 == 7);
  CHECK(left.centroid.x() == doctest::Approx(0.11));
  CHECK(left.centroid.y() == doctest::Approx(0.045));
  // The right border: u in [4, 9).
  CHECK(s[2].bbox.x0 == 4);
  CHECK(s[2].bbox.x1 == 8);
  CHECK(s[2].centroid.x() == doctest::Approx(0.06));
  // Top: the lower rows v in [5, 8) remain; bottom: v in [2, 5).
  CHECK(s[3].bbox.y0 == 5);
  CHECK(s[3].bbox.y1 == 7);
  CHECK(s[3].indices.size() == 30);
  CHECK(s[4].bbox.y0 == 2);
  CHECK(s[4].bbox.y1 == 4);
  for (std::size_t k = 1; k < s.size(); ++k) CHECK(std::is_sorted(s[k].indices.begin(), s[k].indices.end()));
}

TEST_CASE("segmentation.partial_views: every kept fraction, small parts left out, parts not cut again") {
  // Default sides left and right; keep 0.3 of 10 columns = 3 columns x 6 rows = 18 points.
  CHECK(run("keep: [0.3, 0.7]\nmin_points: 1", true).size() == 5);
  CHECK(run("keep: [0.3, 0.7]\nmin_points: 20", true).size() == 3);
  Segment part = block();
  part.part_of = 0;
  const Segments s = run("keep: [0.5]\nmin_points: 1", true, {block(), part});
  CHECK(s.size() == 4);  // two candidates in, the part passes, only the candidate is cut
  CHECK(s[2].part_of == 0);
  CHECK(s[3].part_of == 0);
}

TEST_CASE("segmentation.partial_views: the run sees the candidates unchanged unless phase is always") {
  CHECK(run("min_points: 1", false).size() == 1);
  CHECK(run("min_points: 1\nphase: always", false).size() == 5);
  CHECK(registry().find_node("segmentation.partial_views")->contract.is_phase_aware());
}

TEST_CASE("segmentation.partial_views: fractions outside (0, 1) and unknown sides are config errors") {
  auto error_of = [](const std::string& params) {
    try {
      run(params, true);
    } catch (const Error& e) {
      return std::string(e.what()) + " | param " + e.param();
    }
    return std::string("no error");
  };
  CHECK(error_of("keep: [1.0]").find("param keep") != std::string::npos);
  CHECK(error_of("keep: [0]").find("(0, 1)") != std::string::npos);
  CHECK(error_of("sides: [middle]").find("unknown side 'middle'") != std::string::npos);
}
