// segmentation.mask: a frame that shows one object as one segment — its labelled points, or all
// measured points — with centroid and bounding box; too few points give no segment (reported);
// bad input is a data error naming the node and parameter. Also on the io.washington_rgbd
// fixture tree and, when present, on the real Washington crops with segmentation.normals.
#include <cmath>
#include <filesystem>
#include <functional>

#include "homesight/error.h"
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

constexpr int W = 5, H = 4;
const float kNan = std::numeric_limits<float>::quiet_NaN();

// A 5x4 organized frame, point (u, v) at (0.01 u, 0.01 v, 1 + 0.01 u) m; pixel (1, 1) has no
// depth; the instance image labels the 2x2 block u in [1, 3), v in [1, 3) and pixel (4, 3).
Frame small_frame(bool labels = true) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(W, H);
  Frame f;
  f.intrinsics.width = W, f.intrinsics.height = H;
  if (labels) f.instance_labels.assign(std::size_t(W * H), 0);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      auto& p = (*cloud)(u, v);
      p.x = 0.01f * float(u), p.y = 0.01f * float(v), p.z = 1.0f + 0.01f * float(u);
      if (u == 1 && v == 1) p.x = p.y = p.z = kNan;
      const bool in = (u >= 1 && u < 3 && v >= 1 && v < 3) || (u == 4 && v == 3);
      if (labels && in) f.instance_labels[std::size_t(v * W + u)] = 7;
    }
  cloud->is_dense = false;
  f.cloud = cloud;
  return f;
}

Segments mask_of(const Frame& f, const std::string& params = "") {
  return run_node("segmentation.mask", {{"frame", Value::make(f)}}, params).get<Segments>("segments");
}

Error error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e;
  }
  FAIL("did not throw a homesight error");
  return Error(ErrorCategory::Internal, "unreachable");
}

}  // namespace

TEST_CASE("segmentation.mask, source labels: the labelled points with depth, centroid and bounding box") {
  const Frame f = small_frame();
  const Segments s = mask_of(f, "source: labels\nmin_points: 1");
  REQUIRE(s.size() == 1);
  // (1, 1) is labelled but has no depth.
  CHECK(s[0].indices == std::vector<int>{1 * W + 2, 2 * W + 1, 2 * W + 2, 3 * W + 4});
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (int i : s[0].indices) mean += (*f.cloud)[std::size_t(i)].getVector3fMap();
  mean /= 4.0f;
  CHECK((s[0].centroid - mean).norm() < 1e-6f);
  CHECK(s[0].bbox.x0 == 1);
  CHECK(s[0].bbox.y0 == 1);
  CHECK(s[0].bbox.x1 == 4);
  CHECK(s[0].bbox.y1 == 3);
}

TEST_CASE("segmentation.mask, source valid and auto") {
  const Frame labelled = small_frame(), plain = small_frame(false);
  const Segments all = mask_of(labelled, "source: valid\nmin_points: 1");
  REQUIRE(all.size() == 1);
  CHECK(all[0].point_count() == std::size_t(W * H - 1));  // every finite point
  CHECK(all[0].bbox.x0 == 0);
  CHECK(all[0].bbox.y0 == 0);
  CHECK(all[0].bbox.x1 == W - 1);
  CHECK(all[0].bbox.y1 == H - 1);
  // auto: the labels when the frame has an instance image, else every finite point.
  CHECK(mask_of(labelled, "min_points: 1")[0].point_count() == 4);
  CHECK(mask_of(plain, "min_points: 1")[0].point_count() == std::size_t(W * H - 1));
}

TEST_CASE("segmentation.mask: fewer than min_points usable points give no segment, counted in the report") {
  const Frame f = small_frame();
  NodeHarness h(registry(), "segmentation.mask", "min_points: 5");
  h.input("frame", Value::make(f));
  CHECK(h.process().get<Segments>("segments").empty());
  NodeHarness ok(registry(), "segmentation.mask", "min_points: 4");
  ok.input("frame", Value::make(f));
  CHECK(ok.process().get<Segments>("segments").size() == 1);
  const Json r = h.node().report();
  CHECK(r["frames"] == 1);
  CHECK(r["segments"] == 0);
  CHECK(r["too_few_points"] == 1);
  REQUIRE(r["warnings"].size() == 1);
  CHECK(r["warnings"][0]["message"].get<std::string>().find("fewer than min_points") != std::string::npos);
  CHECK(ok.node().report()["segments"] == 1);
  // An empty cloud is a frame with nothing usable, not an error.
  Frame empty;
  empty.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  CHECK(mask_of(empty, "source: valid").empty());
}

TEST_CASE("segmentation.mask: an unorganized cloud gets no bounding box") {
  Frame f = small_frame();
  auto flat = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(*f.cloud);
  flat->width = std::uint32_t(W * H), flat->height = 1;
  f.cloud = flat;
  const Segments s = mask_of(f, "min_points: 1");
  REQUIRE(s.size() == 1);
  CHECK(s[0].point_count() == 4);
  CHECK(s[0].bbox.empty());
}

TEST_CASE("segmentation.mask: no instance image for source labels, a mismatched one, no cloud: data errors") {
  const Error none = error_of([] { mask_of(small_frame(false), "source: labels"); });
  CHECK(none.category() == ErrorCategory::Data);
  CHECK(none.param() == "source");
  CHECK(!none.node().empty());
  CHECK(none.message().find("no instance image") != std::string::npos);
  Frame odd = small_frame();
  odd.instance_labels.resize(3);
  const Error size = error_of([&] { mask_of(odd); });
  CHECK(size.category() == ErrorCategory::Data);
  CHECK(size.message().find("3 pixels but its cloud 20 points") != std::string::npos);
  CHECK(error_of([] { mask_of(Frame{}); }).category() == ErrorCategory::Data);
}

TEST_CASE("segmentation.mask on io.washington_rgbd crops: the object mask's measured points") {
  NodeHarness reader(registry(), "io.washington_rgbd",
                     "path: '" + test::source_dir() + "/tests/fixtures/io/washington'");
  auto& source = dynamic_cast<SourceNode&>(reader.node());
  std::size_t frames = 0;
  for (const SampleInfo& s : source.enumerate()) {
    if (s.id == "apple_1_4_3" || s.id == "bowl_2_2_3") continue;  // the fixture's broken views
    reader.sample(s);
    const Frame f = reader.process().get<Frame>("frame");
    std::vector<int> expected;
    for (std::size_t i = 0; i < f.instance_labels.size(); ++i)
      if (f.instance_labels[i] != 0 && std::isfinite((*f.cloud)[i].z)) expected.push_back(int(i));
    const Segments seg = mask_of(f, "min_points: 1");
    CAPTURE(s.id);
    REQUIRE(seg.size() == 1);
    CHECK(seg[0].indices == expected);
    ++frames;
  }
  CHECK(frames == 25);
}

TEST_CASE("segmentation.mask + segmentation.normals on the real Washington crops: the mask's points get normals") {
  const std::string real = test::real_data_dir();
  if (real.empty() || !std::filesystem::is_directory(real + "/washington")) {
    MESSAGE("real Washington RGB-D views not found; skipping");
    return;
  }
  NodeHarness reader(registry(), "io.washington_rgbd", "path: '" + real + "/washington'\nsplit: test");
  auto& source = dynamic_cast<SourceNode&>(reader.node());
  const auto samples = source.enumerate();
  REQUIRE(samples.size() > 4);
  std::size_t points = 0, with_normal = 0;
  for (std::size_t k = 0; k < samples.size(); k += samples.size() / 4) {
    reader.sample(samples[k]);
    const Frame f = reader.process().get<Frame>("frame");
    const PortValues m = run_node("segmentation.mask", {{"frame", Value::make(f)}});
    const Segments& seg = m.get<Segments>("segments");
    REQUIRE(seg.size() == 1);
    CHECK(seg[0].point_count() > 500);
    // The object stands ~0.7 m from the camera.
    CHECK(seg[0].centroid.norm() > 0.5f);
    CHECK(seg[0].centroid.norm() < 1.0f);
    const Normals n = run_node("segmentation.normals", {{"frame", Value::make(f)}, {"segments", m.get("segments")}})
                          .get<Normals>("normals");
    for (int i : seg[0].indices) {
      ++points;
      with_normal += std::isfinite((*n.normals)[std::size_t(i)].normal_x);
    }
  }
  CHECK(double(with_normal) / double(points) > 0.9);
}
