// segmentation.normals: integral-image normals (average 3-D gradient, thesis §3.3.4), robust to
// NaN holes — compared with stock PCL on synthetic holes and on the real scans.
#include <pcl/features/integral_image_normal.h>

#include <cstring>
#include <random>

#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

Normals normals_of(const Frame& f, const std::string& params = "") {
  return run_node("segmentation.normals", {{"frame", Value::make(f)}}, params).get<Normals>("normals");
}

pcl::PointCloud<pcl::Normal> pcl_normals(const Frame& f) {
  pcl::IntegralImageNormalEstimation<pcl::PointXYZRGBA, pcl::Normal> ne;
  ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
  ne.setMaxDepthChangeFactor(0.02f);
  ne.setNormalSmoothingSize(10.0f);
  ne.setInputCloud(f.cloud);
  pcl::PointCloud<pcl::Normal> out;
  ne.compute(out);
  return out;
}

// Valid pixels within `radius` pixels of a NaN pixel (not on the image's outer `margin`).
std::vector<int> near_holes(const Frame& f, int radius, int margin) {
  const auto& c = *f.cloud;
  const int W = int(c.width), H = int(c.height);
  std::vector<int> out;
  for (int v = margin; v < H - margin; ++v)
    for (int u = margin; u < W - margin; ++u) {
      if (!std::isfinite(c(u, v).z)) continue;
      bool near = false;
      for (int dv = -radius; dv <= radius && !near; ++dv)
        for (int du = -radius; du <= radius && !near; ++du) {
          const int x = u + du, y = v + dv;
          near = x >= 0 && y >= 0 && x < W && y < H && !std::isfinite(c(x, y).z);
        }
      if (near) out.push_back(v * W + u);
    }
  return out;
}

template <class Cloud>
double share_with_normal(const Cloud& normals, const std::vector<int>& pixels) {
  std::size_t n = 0;
  for (int i : pixels) n += std::isfinite(normals[std::size_t(i)].normal_x);
  return pixels.empty() ? 0.0 : double(n) / double(pixels.size());
}

}  // namespace

TEST_CASE("a flat floor gets the floor's normal everywhere, pointing at the camera") {
  Scene s;
  const Frame f = render(s);
  const Normals n = normals_of(f);
  REQUIRE(n.normals->size() == f.cloud->size());
  CHECK(n.normals->width == 640);
  CHECK(n.normals->height == 480);
  const Eigen::Vector3f truth = floor_plane(s).coefficients.head<3>();
  std::size_t valid = 0, good = 0, towards = 0;
  for (std::size_t i = 0; i < f.cloud->size(); ++i) {
    // In range: towards the horizon the floor's depth steps between rows exceed the depth-change
    // threshold, and those pixels rightly get no normal.
    if (!std::isfinite((*f.cloud)[i].z) || (*f.cloud)[i].z > 3.0f) continue;
    ++valid;
    const Eigen::Vector3f v = (*n.normals)[i].getNormalVector3fMap();
    if (!v.allFinite()) continue;
    good += v.dot(truth) > 0.999f;
    towards += v.dot((*f.cloud)[i].getVector3fMap()) < 0;
  }
  REQUIRE(valid > 100000);
  CHECK(double(good) / double(valid) > 0.99);  // image borders included: the windows shrink there
  CHECK(double(towards) / double(valid) > 0.99);
}

TEST_CASE("pixels next to NaN holes keep their normals (stock PCL loses them)") {
  Scene s = room_scene();
  s.hole_fraction = 0.04;
  const Frame f = render(s);
  const auto pixels = near_holes(f, 2, 12);
  REQUIRE(pixels.size() > 10000);
  const double ours = share_with_normal(*normals_of(f).normals, pixels);
  const double stock = share_with_normal(pcl_normals(f), pixels);
  MESSAGE("near holes with a normal: ours " << ours << ", PCL " << stock);
  CHECK(ours > 0.97);
  CHECK(stock < 0.5);
  // ... and they are right: on the floor, next to the holes.
  const Normals n = normals_of(f);
  const Eigen::Vector3f truth = floor_plane(s).coefficients.head<3>();
  std::size_t floor = 0, right = 0;
  for (int i : pixels) {
    if (f.class_labels[std::size_t(i)] != std::uint8_t(PixelClass::Floor)) continue;
    const Eigen::Vector3f v = (*n.normals)[std::size_t(i)].getNormalVector3fMap();
    if (!v.allFinite()) continue;
    ++floor;
    right += v.dot(truth) > 0.98f;
  }
  REQUIRE(floor > 1000);
  CHECK(double(right) / double(floor) > 0.9);
}

TEST_CASE("real scans: most valid pixels near holes get normals") {
  for (const char* name : {"milk_cartoon_all_small_clorox.pcd", "region_growing_rgb_tutorial.pcd"}) {
    auto f = load_real(name);
    if (!f) continue;
    const auto pixels = near_holes(*f, 2, 12);
    REQUIRE(pixels.size() > 1000);
    const double ours = share_with_normal(*normals_of(*f).normals, pixels);
    const double stock = share_with_normal(pcl_normals(*f), pixels);
    MESSAGE(std::string(name) << ": near holes with a normal: ours " << ours << ", PCL " << stock);
    CHECK(ours > 0.9);
    CHECK(ours > stock + 0.2);
  }
}

TEST_CASE("points outside the given indices take no part and get no normal") {
  const Frame f = render(Scene{});
  Indices keep;
  for (int i = 0; i < int(f.cloud->size()); ++i)
    if (std::isfinite((*f.cloud)[std::size_t(i)].z) && (*f.cloud)[std::size_t(i)].z < 2.0f) keep.indices.push_back(i);
  const Normals n = run_node("segmentation.normals", {{"frame", Value::make(f)}, {"indices", Value::make(keep)}})
                        .get<Normals>("normals");
  std::size_t outside_with = 0, inside_with = 0;
  std::vector<char> in(f.cloud->size(), 0);
  for (int i : keep.indices) in[std::size_t(i)] = 1;
  for (std::size_t i = 0; i < f.cloud->size(); ++i) {
    const bool has = std::isfinite((*n.normals)[i].normal_x);
    (in[i] ? inside_with : outside_with) += has;
  }
  CHECK(outside_with == 0);
  CHECK(inside_with > keep.indices.size() * 9 / 10);
}

TEST_CASE("a depth step is not smoothed over: a box's front keeps its own normal") {
  Scene s;
  s.boxes.push_back({{-0.3, 0.0, 1.5}, {0.3, 0.6, 1.8}});
  const Frame f = render(s);
  const Normals n = normals_of(f);
  // The box front faces the camera: normal (0, 0, -1) in the world's Z → in the camera frame
  // (0, sin(pitch), -cos(pitch)).
  const Eigen::Vector3f front(0.f, float(std::sin(s.pitch)), float(-std::cos(s.pitch)));
  std::size_t on_front = 0, right = 0;
  for (std::size_t i = 0; i < f.cloud->size(); ++i) {
    const auto& p = (*f.cloud)[i];
    if (f.class_labels[i] != std::uint8_t(PixelClass::Object) || !std::isfinite(p.z)) continue;
    const Eigen::Vector3f v = (*n.normals)[i].getNormalVector3fMap();
    if (!v.allFinite() || std::fabs(v.dot(front)) < 0.5f) continue;  // the top face
    ++on_front;
    right += v.dot(front) > 0.98f;
  }
  REQUIRE(on_front > 1000);
  CHECK(double(right) / double(on_front) > 0.85);
}

TEST_CASE("an unorganized cloud gets no normals, with a warning in the report") {
  Frame f = cloud_frame({pcl::PointXYZRGBA(), pcl::PointXYZRGBA(), pcl::PointXYZRGBA()}, 3, 1);
  NodeHarness h(registry(), "segmentation.normals");
  h.input("frame", Value::make(f));
  const auto out = h.process();
  const Normals& n = out.get<Normals>("normals");
  CHECK(n.normals->size() == 3);
  CHECK(!std::isfinite((*n.normals)[0].normal_x));
  const Json r = h.node().report();
  REQUIRE(r["warnings"].size() == 1);
  CHECK(r["warnings"][0]["message"].get<std::string>().find("unorganized") != std::string::npos);
}

TEST_CASE("indices from another frame are refused with a clear message") {
  const Frame f = render(Scene{});
  Indices bad{{5, 3}};
  CHECK_THROWS_WITH_AS(run_node("segmentation.normals", {{"frame", Value::make(f)}, {"indices", Value::make(bad)}}),
                       doctest::Contains("ascending"), Error);
}

namespace {

// Two segments far apart in the image (two row spans) and one next to the first (merged span).
Segments test_segments(const Frame& f) {
  const int W = int(f.cloud->width), H = int(f.cloud->height);
  Segments out(3);
  auto box = [&](Segment& s, int u0, int u1, int v0, int v1) {
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u)
        if (std::isfinite((*f.cloud)[std::size_t(v * W + u)].z)) s.indices.push_back(v * W + u);
  };
  box(out[0], 100, 220, 40, 90);
  box(out[1], 400, 520, H - 120, H - 2);
  box(out[2], 300, 340, 95, 130);
  return out;
}

}  // namespace

TEST_CASE(
    "normals of segments only: the segments' points get the whole-frame normals bit for bit, no other point any") {
  std::vector<Frame> frames{render(Scene{})};
  for (const char* name : {"milk_cartoon_all_small_clorox.pcd", "region_growing_rgb_tutorial.pcd"})
    if (auto f = load_real(name)) frames.push_back(*f);
  for (const Frame& f : frames) {
    const Segments segs = test_segments(f);
    const Normals all = normals_of(f);
    const Normals some = run_node("segmentation.normals", {{"frame", Value::make(f)}, {"segments", Value::make(segs)}})
                             .get<Normals>("normals");
    std::vector<char> in(f.cloud->size(), 0);
    for (const Segment& s : segs)
      for (int i : s.indices) in[std::size_t(i)] = 1;
    std::size_t same = 0, wanted = 0, stray = 0;
    for (std::size_t i = 0; i < f.cloud->size(); ++i) {
      const auto &a = (*all.normals)[i], &b = (*some.normals)[i];
      if (!in[i]) {
        stray += std::isfinite(b.normal_x);
        continue;
      }
      ++wanted;
      same += std::memcmp(a.normal, b.normal, 3 * sizeof(float)) == 0 ||
              (!std::isfinite(a.normal_x) && !std::isfinite(b.normal_x));
    }
    REQUIRE(wanted > 1000);
    CHECK(same == wanted);
    CHECK(stray == 0);
  }
}

TEST_CASE(
    "normals of small segments anywhere (image edges, block edges, any smoothing) are the whole-frame ones bit for "
    "bit") {
  // A scan of a segment computes only the columns its windows reach, its prefix sums restarting
  // on fixed column blocks: boxes at the image's sides and across block boundaries, with
  // windows smaller and larger than a block.
  std::vector<Frame> frames{render(Scene{})};
  if (auto f = load_real("milk_cartoon_all_small_clorox.pcd")) frames.push_back(*f);
  std::mt19937 rng(7);
  for (const Frame& f : frames)
    for (const char* smoothing :
         {"normal_smoothing: 10", "normal_smoothing: 3", "normal_smoothing: 33", "normal_smoothing: 70"}) {
      CAPTURE(smoothing);
      const int W = int(f.cloud->width), H = int(f.cloud->height);
      Segments segs;
      auto box = [&](int u0, int u1, int v0, int v1) {
        Segment s;
        for (int v = v0; v < v1; ++v)
          for (int u = u0; u < u1; ++u)
            if (std::isfinite((*f.cloud)[std::size_t(v * W + u)].z)) s.indices.push_back(v * W + u);
        if (!s.indices.empty()) segs.push_back(s);
      };
      box(0, 3, 0, 40), box(W - 2, W, H - 30, H), box(31, 33, 100, 104), box(63, 65, 300, 302);
      for (int k = 0; k < 6; ++k) {
        const int u0 = int(rng() % unsigned(W - 1)), v0 = int(rng() % unsigned(H - 1));
        box(u0, std::min(W, u0 + 1 + int(rng() % 40)), v0, std::min(H, v0 + 1 + int(rng() % 20)));
      }
      const Normals all =
          run_node("segmentation.normals", {{"frame", Value::make(f)}}, smoothing).get<Normals>("normals");
      const Normals some =
          run_node("segmentation.normals", {{"frame", Value::make(f)}, {"segments", Value::make(segs)}}, smoothing)
              .get<Normals>("normals");
      std::size_t same = 0, wanted = 0, with_normal = 0;
      for (const Segment& s : segs)
        for (int i : s.indices) {
          const auto &a = (*all.normals)[std::size_t(i)], &b = (*some.normals)[std::size_t(i)];
          ++wanted;
          with_normal += std::isfinite(a.normal_x);
          same += std::memcmp(a.normal, b.normal, 3 * sizeof(float)) == 0 ||
                  (!std::isfinite(a.normal_x) && !std::isfinite(b.normal_x));
        }
      REQUIRE(wanted > 100);
      CHECK(with_normal > wanted / 2);
      CHECK(same == wanted);
    }
}

TEST_CASE("recycled output clouds hold nothing of earlier frames: NaN outside this frame's segments") {
  // The node recycles its 9.8 MB clouds and resets only what the last frame wrote: run it on
  // changing segments (and once on the whole frame), letting each output go before the next.
  const Frame f = render(Scene{});
  const Normals all = normals_of(f);
  const int W = int(f.cloud->width);
  auto box = [&](int u0, int u1, int v0, int v1) {
    Segments out(1);
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u)
        if (std::isfinite((*f.cloud)[std::size_t(v * W + u)].z)) out[0].indices.push_back(v * W + u);
    return out;
  };
  const std::vector<Segments> frames{test_segments(f),       box(10, 200, 300, 420), Segments{},
                                     box(500, 630, 20, 200), test_segments(f),       box(10, 200, 300, 420)};
  for (int round = 0; round < 3; ++round)
    for (const Segments& segs : frames) {
      const bool whole = segs.empty() && round == 1;  // once, the whole frame (no segments input)
      const Normals got =
          whole ? normals_of(f)
                : run_node("segmentation.normals", {{"frame", Value::make(f)}, {"segments", Value::make(segs)}})
                      .get<Normals>("normals");
      std::vector<char> in(f.cloud->size(), whole ? 1 : 0);
      for (const Segment& s : segs)
        for (int i : s.indices) in[std::size_t(i)] = 1;
      std::size_t stray = 0, differ = 0;
      for (std::size_t i = 0; i < f.cloud->size(); ++i) {
        const auto &a = (*all.normals)[i], &b = (*got.normals)[i];
        if (!in[i])
          stray += std::isfinite(b.normal_x) || std::isfinite(b.curvature);
        else
          differ += std::memcmp(a.normal, b.normal, 3 * sizeof(float)) != 0 && std::isfinite(a.normal_x);
      }
      CHECK(stray == 0);
      CHECK(differ == 0);
    }
}

TEST_CASE("segments from another frame are refused with a clear message; no segments, no normals") {
  const Frame f = render(Scene{});
  Segments bad(1);
  bad[0].indices = {10, int(f.cloud->size()) + 5};
  CHECK_THROWS_WITH_AS(run_node("segmentation.normals", {{"frame", Value::make(f)}, {"segments", Value::make(bad)}}),
                       doctest::Contains("outside the frame"), Error);
  const Normals none =
      run_node("segmentation.normals", {{"frame", Value::make(f)}, {"segments", Value::make(Segments{})}})
          .get<Normals>("normals");
  REQUIRE(none.normals->size() == f.cloud->size());
  std::size_t with = 0;
  for (const auto& n : none.normals->points) with += std::isfinite(n.normal_x);
  CHECK(with == 0);
}
