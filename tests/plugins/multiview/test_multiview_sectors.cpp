// multiview.sectors (thesis §6.3.4, figure 6-5): views average within their sector, sectors
// count equally.
#include <cmath>

#include "../fusion/fusion_fixtures.h"
#include "homesight/types/detection.h"
#include "homesight/types/semantic_map.h"
#include "algorithms/multiview_map.h"
#include "algorithms/view_decision.h"

using namespace homesight;
using namespace homesight::fusiontest;

namespace {
const std::vector<std::string> kLabels = {"chair", "sofa"};
const Eigen::Vector3d kObject(1.0, 2.0, 0.4);
constexpr double kPi = 3.14159265358979323846;

// One view of the object from `angle` (radians, map frame, seen from the object) at 2 m.
PortValues view(NodeHarness& h, int& n, double angle, std::size_t points, const Scores& s) {
  const double rx = kObject.x() + 2 * std::cos(angle), ry = kObject.y() + 2 * std::sin(angle);
  const Frame f = posed_frame(rx, ry, angle + kPi);
  h.sample(sample("f" + std::to_string(n), "run", n));
  ++n;
  h.input("frame", Value::make(f)).input("segments", Value::make(Segments{candidate_at(f, kObject, points)}));
  h.input("scores", Value::make(ScoresList{s}));
  return h.process();
}
double deg(double d) { return d * kPi / 180; }
}  // namespace

TEST_CASE("sector of a robot position: 12 sectors of 30° from the map's +x axis, counter-clockwise") {
  using fusion::MultiviewMap;
  const Eigen::Vector3d o(1, 1, 0);
  CHECK(MultiviewMap::sector_of(o + Eigen::Vector3d(1, 0.01, 0), o, 12) == 0);
  CHECK(MultiviewMap::sector_of(o + Eigen::Vector3d(0, 1, 0), o, 12) == 3);
  CHECK(MultiviewMap::sector_of(o + Eigen::Vector3d(-1, 0.01, 0), o, 12) == 5);
  CHECK(MultiviewMap::sector_of(o + Eigen::Vector3d(-1, -0.01, 0), o, 12) == 6);
  CHECK(MultiviewMap::sector_of(o + Eigen::Vector3d(1, -0.01, 0), o, 12) == 11);
  CHECK(MultiviewMap::sector_of(o + Eigen::Vector3d(0.5, 0.5, 0), o, 4) == 0);
  CHECK(MultiviewMap::sector_of(o + Eigen::Vector3d(-0.5, 0.5, 0), o, 4) == 1);
}

TEST_CASE("figure 6-5 by hand: within-sector weighted average, then the mean of the sectors") {
  NodeHarness h(test::plugin_registry(), "multiview.sectors");
  int n = 0;
  // Sector 0 (15°): 100 points say chair, 300 points say sofa -> sector 0: chair 0.25, sofa 0.75.
  view(h, n, deg(15), 100, scores(kLabels, {1, 0}));
  view(h, n, deg(20), 300, scores(kLabels, {0, 1}));
  // Sector 3 (100°): 50 points say chair -> sector 3: chair 1.
  const PortValues out = view(h, n, deg(100), 50, scores(kLabels, {1, 0}));
  const MapObject& o = out.get<SemanticMap>("map").objects.at(0);
  CHECK(o.views == 3);
  REQUIRE(o.sector_views.size() == 12);
  CHECK(o.sector_views[0] == 2);
  CHECK(o.sector_views[3] == 1);
  CHECK(o.scores.values[0] == doctest::Approx((0.25 + 1.0) / 2));
  CHECK(o.scores.values[1] == doctest::Approx((0.75 + 0.0) / 2));
  CHECK(o.label == "chair");
  CHECK(out.get<fusion::ViewDecisions>("decisions").views.at(0).sector == 3);
  const Json rep = h.node().report();
  const Json& sectors = rep["by_sequence"]["run"]["objects"][0]["sectors"];
  REQUIRE(sectors.size() == 2);
  CHECK(sectors[0]["sector"] == 0);
  CHECK(sectors[0]["views"] == 2);
  CHECK(sectors[0]["scores"]["sofa"].get<double>() == doctest::Approx(0.75));
  CHECK(sectors[1]["sector"] == 3);
  // The same views by position alone: the 300-point sofa view wins.
  NodeHarness p(test::plugin_registry(), "multiview.position");
  n = 0;
  view(p, n, deg(15), 100, scores(kLabels, {1, 0}));
  view(p, n, deg(20), 300, scores(kLabels, {0, 1}));
  const PortValues pout = view(p, n, deg(100), 50, scores(kLabels, {1, 0}));
  const MapObject& q = pout.get<SemanticMap>("map").objects.at(0);
  CHECK(q.scores.values[0] == doctest::Approx(150.0 / 450.0));
  CHECK(q.label == "sofa");
  CHECK(q.sector_views.empty());
}

TEST_CASE("a robot that stops in front of an object does not outvote the rest: sectors beat position") {
  // A chair seen once from eight directions, rightly but without much certainty; then the robot
  // stops in front of it (against the light) for 30 frames, where every close view says sofa.
  NodeHarness pos(test::plugin_registry(), "multiview.position");
  NodeHarness sec(test::plugin_registry(), "multiview.sectors");
  int np = 0, ns = 0;
  for (int k = 0; k < 8; ++k) {
    view(pos, np, deg(10 + 45 * k), 500, scores(kLabels, {0.6f, 0.4f}));
    view(sec, ns, deg(10 + 45 * k), 500, scores(kLabels, {0.6f, 0.4f}));
  }
  PortValues last_p, last_s;
  for (int k = 0; k < 30; ++k) {
    last_p = view(pos, np, deg(12), 800, scores(kLabels, {0.2f, 0.8f}));
    last_s = view(sec, ns, deg(12), 800, scores(kLabels, {0.2f, 0.8f}));
  }
  const MapObject& p = last_p.get<SemanticMap>("map").objects.at(0);
  const MapObject& s = last_s.get<SemanticMap>("map").objects.at(0);
  CHECK(p.views == 38);
  CHECK(s.views == 38);
  CHECK(p.label == "sofa");   // 30 views from one place outvote 8 from everywhere
  CHECK(s.label == "chair");  // one sector = one vote
  CHECK(s.sector_views[0] == 31);
  // Sector 0: (500·0.6 + 30·800·0.2) / 24500; seven others: 0.6 each.
  const double s0 = (500 * 0.6 + 30 * 800 * 0.2) / 24500.0;
  CHECK(s.scores.values[0] == doctest::Approx((7 * 0.6 + s0) / 8));
}

TEST_CASE("sectors: an empty sector does not dilute, a tie is undecided") {
  NodeHarness h(test::plugin_registry(), "multiview.sectors", "sectors: 4");
  int n = 0;
  view(h, n, deg(45), 100, scores(kLabels, {1, 0}));
  const MapObject o = view(h, n, deg(135), 100, scores(kLabels, {0, 1})).get<SemanticMap>("map").objects.at(0);
  CHECK(o.sector_views == std::vector<std::size_t>{1, 1, 0, 0});
  CHECK(o.scores.values[0] == doctest::Approx(0.5));
  CHECK(o.label == "undecided");
}

TEST_CASE("min_views: an object stays unknown until it has been seen that often") {
  NodeHarness h(test::plugin_registry(), "multiview.sectors", "min_views: 2");
  int n = 0;
  const PortValues first = view(h, n, deg(45), 100, scores(kLabels, {1, 0}));
  CHECK(first.get<SemanticMap>("map").objects.at(0).label.empty());
  CHECK(first.get<Detections>("detections").at(0).label.empty());
  // Its fused scores are kept: the second view decides from both.
  CHECK(first.get<SemanticMap>("map").objects.at(0).scores.values[0] == doctest::Approx(1.0));
  const PortValues second = view(h, n, deg(100), 100, scores(kLabels, {0.8f, 0.2f}));
  CHECK(second.get<SemanticMap>("map").objects.at(0).label == "chair");
  CHECK(second.get<Detections>("detections").at(0).label == "chair");
}
