// The semantic map picture: label placement without overlaps, and the map.semantic node's files.
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "../fusion/fusion_fixtures.h"
#include "homesight/types/semantic_map.h"
#include "algorithms/map_render.h"
#include "algorithms/view_decision.h"

using namespace homesight;
using namespace homesight::fusiontest;
namespace fs = std::filesystem;

namespace {
// 25 objects packed into a 3 x 2.5 m corner of a room, at least 0.3 m apart (seeded).
std::vector<Eigen::Vector2d> crowded(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 3.0), uy(0.0, 2.5);
  std::vector<Eigen::Vector2d> out;
  while (out.size() < n) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    bool ok = true;
    for (const auto& q : out) ok = ok && (p - q).norm() >= 0.3;
    if (ok) out.push_back(p);
  }
  return out;
}

void check_disjoint(const std::vector<fusion::Box>& boxes) {
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      CAPTURE(i);
      CAPTURE(j);
      CHECK_FALSE(boxes[i].intersects(boxes[j]));
    }
}

const char* kNames[] = {"red sofa",       "blue office chair",     "black backpack", "cardboard box",
                        "yellow ball",    "red fire extinguisher", "grey trashcan",  "white lamp",
                        "wooden cabinet", "green suitcase"};
}  // namespace

TEST_CASE("place_labels: 25 crowded objects, no two label boxes intersect, no box hides a marker") {
  for (unsigned seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    const auto pos = crowded(25, seed);
    std::vector<fusion::LabelRequest> req;
    for (std::size_t i = 0; i < pos.size(); ++i) req.push_back({pos[i] * 80.0, 110.0 + 10.0 * double(i % 4), 40.0});
    const auto boxes = fusion::place_labels(req, 6.0);
    REQUIRE(boxes.size() == 25);
    check_disjoint(boxes);
    for (const auto& b : boxes)
      for (const auto& r : req) {
        const fusion::Box marker{r.anchor.x() - 6, r.anchor.y() - 6, r.anchor.x() + 6, r.anchor.y() + 6};
        CHECK_FALSE(b.intersects(marker));
      }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      CHECK(boxes[i].width() == doctest::Approx(req[i].width));
      CHECK(boxes[i].height() == doctest::Approx(req[i].height));
    }
  }
}

TEST_CASE("draw_map: 25 objects with snapshots, every label in the SVG, boxes disjoint on the canvas") {
  fusion::MapPictureInput in;
  for (int x = -10; x < 70; ++x)
    for (int y = -10; y < 60; ++y) in.floor_cells.push_back({x, y});
  for (int t = 0; t < 50; ++t) in.trail.emplace_back(0.2 + 0.05 * t, 2.8);
  const auto pos = crowded(25, 7);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    fusion::MapPictureObject o;
    o.id = int(i);
    o.position = pos[i];
    o.label = i == 3   ? "undecided"
              : i == 4 ? "unknown"
                       : std::string(kNames[i % 10]) + (i >= 10 ? " " + std::to_string(i) : "");
    o.kind = i == 3   ? fusion::MapLabelKind::Undecided
             : i == 4 ? fusion::MapLabelKind::Unknown
                      : fusion::MapLabelKind::Decided;
    o.confidence = 0.5 + 0.02 * double(i);
    o.views = i + 1;
    o.snapshot = cv::Mat(40 + int(i), 30, CV_8UC3, cv::Scalar(30, 60, 200));
    o.snapshot_path = "snapshots/object_" + std::to_string(i) + ".png";
    in.objects.push_back(o);
  }
  const fusion::MapPicture pic = fusion::draw_map(in);
  REQUIRE(pic.boxes.size() == 25);
  check_disjoint(pic.boxes);
  for (const auto& b : pic.boxes) {  // on the canvas
    CHECK(b.x0 >= 0);
    CHECK(b.y0 >= 0);
    CHECK(b.x1 <= pic.png.cols);
    CHECK(b.y1 <= pic.png.rows);
  }
  for (const auto& o : in.objects) {
    CHECK_MESSAGE(pic.svg.find(">#" + std::to_string(o.id) + " " + o.label + "</text>") != std::string::npos, o.label);
    CHECK(pic.svg.find("href=\"" + o.snapshot_path + "\"") != std::string::npos);
  }
  CHECK(pic.svg.find("<polyline id=\"trail\"") != std::string::npos);
  // The trail is red in the PNG: some pixel on it is (B, G, R) = (30, 30, 220).
  const Eigen::Vector2d m = pic.markers[0];
  CHECK(m.x() > 0);
  int red = 0;
  for (int y = 0; y < pic.png.rows; ++y)
    for (int x = 0; x < pic.png.cols; ++x) red += pic.png.at<cv::Vec3b>(y, x) == cv::Vec3b(30, 30, 220);
  CHECK(red > 50);
  CHECK(fusion::xml_escape("a<b&\"c\"") == "a&lt;b&amp;&quot;c&quot;");
  if (const char* dir = std::getenv("HOMESIGHT_FUSION_PICTURES"))
    cv::imwrite(std::string(dir) + "/layout25.png", pic.png);
}

TEST_CASE("map.semantic: json, svg, png and snapshots of a small run") {
  NodeHarness h(test::plugin_registry(), "map.semantic", "pixel_stride: 1\ncell_size: 0.1");
  // A 4 x 2 organized cloud: the top row an object (red), the bottom row floor points.
  auto make_frame = [](double rx) {
    Frame f = posed_frame(rx, 0.0, 0.0);
    auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
    c->width = 4, c->height = 2;
    c->resize(8);
    for (int i = 0; i < 8; ++i) {
      auto& p = c->points[std::size_t(i)];
      const bool floor = i >= 4;
      // camera at height 1 looking along +x: optical y down; a floor point 2 m ahead is (x, 1, 2).
      p.x = float(0.1 * (i % 4)), p.y = floor ? 1.0f : 0.5f, p.z = 2.0f;
      p.r = floor ? 90 : 220, p.g = floor ? 90 : 20, p.b = floor ? 90 : 20;
    }
    f.cloud = c;
    return f;
  };
  SemanticMap map;
  map.sequence = "run";
  MapObject o;
  o.id = 0, o.label = "red sofa", o.position = {2.0, 0.0, 0.5}, o.views = 2;
  o.scores = scores({"red sofa", "red chair"}, {0.8f, 0.2f});
  o.sector_views = {2, 0, 0, 0};
  MapObject u;
  u.id = 1, u.label = "", u.position = {2.5, 1.0, 0.3}, u.views = 1;
  u.scores = scores({"red sofa", "red chair"}, {0, 0});
  map.objects = {o, u};
  fusion::ViewDecisions d;
  d.sequence = "run";
  fusion::ViewDecision v;
  v.segment = 0, v.object = 0;
  d.views = {v};
  Segment seg;
  seg.indices = {0, 1, 2, 3};
  for (int k = 0; k < 2; ++k) {
    const Frame f = make_frame(0.5 * k);
    h.sample(sample("f" + std::to_string(k), "run", k));
    h.input("frame", Value::make(f)).input("map", Value::make(map)).input("decisions", Value::make(d));
    h.input("segments", Value::make(Segments{seg}));
    h.process();
  }
  test::TempDir tmp("homesight-fusion-map");
  h.node().write_artifacts(tmp.path());
  const Json j = Json::parse(test::read_file(tmp / "semantic_map.json"));
  CHECK(j["sequence"] == "run");
  CHECK(j["frames"] == 2);
  REQUIRE(j["objects"].size() == 2);
  CHECK(j["objects"][0]["label"] == "red sofa");
  CHECK(j["objects"][0]["confidence"].get<double>() == doctest::Approx(0.8));
  CHECK(j["objects"][0]["views"] == 2);
  CHECK(j["objects"][0]["sectors_seen"] == Json::array({0}));
  CHECK(j["objects"][0]["snapshot"] == "snapshots/object_0.png");
  CHECK(j["objects"][1]["label"] == "unknown");
  CHECK(j["objects"][1]["snapshot"].is_null());
  REQUIRE(j["trajectory"].size() == 2);
  CHECK(j["trajectory"][1][0].get<double>() == doctest::Approx(0.5));
  CHECK(j["floor"]["cells"].get<int>() >= 2);  // floor points 2 m ahead of both positions
  const cv::Mat snap = cv::imread(tmp / "snapshots/object_0.png");
  REQUIRE(!snap.empty());
  CHECK(snap.cols == 4);
  CHECK(snap.at<cv::Vec3b>(0, 0) == cv::Vec3b(20, 20, 220));
  const std::string svg = test::read_file(tmp / "semantic_map.svg");
  CHECK(svg.find(">#0 red sofa</text>") != std::string::npos);
  CHECK(svg.find(">#1 unknown</text>") != std::string::npos);
  const cv::Mat png = cv::imread(tmp / "semantic_map.png");
  CHECK(png.cols == j["picture"]["width"].get<int>());
  const Json r = h.node().report();
  CHECK(r["run"]["objects"] == 2);
  CHECK(r["run"]["unknown"] == 1);
}

TEST_CASE("map.semantic: a decision for a segment that is not there is a data error") {
  NodeHarness h(test::plugin_registry(), "map.semantic");
  fusion::ViewDecisions d;
  fusion::ViewDecision v;
  v.segment = 3, v.object = 0;
  d.views = {v};
  h.sample(sample("f7"));
  h.input("frame", Value::make(posed_frame(0, 0))).input("map", Value::make(SemanticMap{}));
  h.input("decisions", Value::make(d)).input("segments", Value::make(Segments{}));
  try {
    h.process();
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.node() == "map.semantic");
    CHECK(e.port() == "segments");
    CHECK(e.sample() == "f7");
  }
}
