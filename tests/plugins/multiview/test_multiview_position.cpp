// multiview.position (thesis §5.5): association by position in the map, point-count weighting.
#include "../fusion/fusion_fixtures.h"
#include "homesight/types/detection.h"
#include "homesight/types/semantic_map.h"
#include "algorithms/view_decision.h"

using namespace homesight;
using namespace homesight::fusiontest;

namespace {
const std::vector<std::string> kLabels = {"chair", "sofa"};

struct Rig {
  NodeHarness h;
  int n = 0;
  explicit Rig(const std::string& type = "multiview.position", const std::string& params = "")
      : h(test::plugin_registry(), type, params) {}
  // One frame from robot position (rx, ry) with candidates at map points.
  PortValues frame(double rx, double ry, const std::vector<std::tuple<Eigen::Vector3d, std::size_t, Scores>>& cands,
                   const std::string& seq = "run") {
    const Frame f = posed_frame(rx, ry, std::atan2(-ry, -rx));
    Segments segs;
    ScoresList sl;
    for (const auto& [m, points, s] : cands) {
      segs.push_back(candidate_at(f, m, points));
      sl.push_back(s);
    }
    h.sample(sample("f" + std::to_string(n), seq, n));
    ++n;
    h.input("frame", Value::make(f)).input("segments", Value::make(segs)).input("scores", Value::make(sl));
    return h.process();
  }
};
}  // namespace

TEST_CASE("association: two views 0.25 m apart join, 0.35 m apart do not") {
  for (const auto& [gap, objects] : std::vector<std::pair<double, std::size_t>>{{0.25, 1}, {0.35, 2}}) {
    CAPTURE(gap);
    Rig r;
    r.frame(0, 0, {{Eigen::Vector3d(2.0, 1.0, 0.4), 1000, scores(kLabels, {1, 0})}});
    const PortValues out = r.frame(0.5, 0, {{Eigen::Vector3d(2.0 + gap, 1.0, 0.4), 1000, scores(kLabels, {1, 0})}});
    const SemanticMap& m = out.get<SemanticMap>("map");
    CHECK(m.sequence == "run");
    CHECK(m.objects.size() == objects);
    const auto& d = out.get<fusion::ViewDecisions>("decisions");
    REQUIRE(d.views.size() == 1);
    CHECK(d.views[0].object == int(objects) - 1);
  }
}

TEST_CASE("the radius is a parameter; 3d distances count height too") {
  Rig wide("multiview.position", "association_radius: 0.4");
  wide.frame(0, 0, {{Eigen::Vector3d(2.0, 1.0, 0.4), 1000, scores(kLabels, {1, 0})}});
  CHECK(wide.frame(0, 0, {{Eigen::Vector3d(2.35, 1.0, 0.4), 10, scores(kLabels, {1, 0})}})
            .get<SemanticMap>("map")
            .objects.size() == 1);
  // Floor distance 0.2 m, but 0.3 m apart in height: joins on the floor, not in 3-D.
  for (const auto& [space, objects] : std::vector<std::pair<std::string, std::size_t>>{{"floor", 1}, {"3d", 2}}) {
    Rig r("multiview.position", "association_space: " + space);
    r.frame(0, 0, {{Eigen::Vector3d(2.0, 1.0, 0.2), 1000, scores(kLabels, {1, 0})}});
    CHECK(r.frame(0, 0, {{Eigen::Vector3d(2.2, 1.0, 0.5), 1000, scores(kLabels, {1, 0})}})
              .get<SemanticMap>("map")
              .objects.size() == objects);
  }
}

TEST_CASE("nearest object wins; candidates of one frame may start and join objects") {
  Rig r;
  r.frame(0, 0,
          {{Eigen::Vector3d(2.0, 0.0, 0.4), 100, scores(kLabels, {1, 0})},
           {Eigen::Vector3d(2.5, 0.0, 0.4), 100, scores(kLabels, {0, 1})}});
  const PortValues out = r.frame(0, 0, {{Eigen::Vector3d(2.3, 0.0, 0.4), 100, scores(kLabels, {0, 1})}});
  CHECK(out.get<fusion::ViewDecisions>("decisions").views[0].object == 1);  // 0.2 m from #1, 0.3 m from #0
  CHECK(out.get<SemanticMap>("map").objects.size() == 2);
}

TEST_CASE("point-count weighting of scores and position") {
  Rig r;
  r.frame(0, 0, {{Eigen::Vector3d(2.0, 0.0, 0.4), 3000, scores(kLabels, {1, 0})}});
  const PortValues out = r.frame(0, 0, {{Eigen::Vector3d(2.2, 0.0, 0.4), 1000, scores(kLabels, {0, 1})}});
  const MapObject& o = out.get<SemanticMap>("map").objects.at(0);
  CHECK(o.views == 2);
  CHECK(o.scores.values[0] == doctest::Approx(0.75));
  CHECK(o.scores.values[1] == doctest::Approx(0.25));
  CHECK(o.label == "chair");
  CHECK(o.position.x() == doctest::Approx(2.05));
  CHECK(o.position.y() == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(o.position.z() == doctest::Approx(0.4));
  // The candidate's current decision is its object's.
  const Detections& d = out.get<Detections>("detections");
  REQUIRE(d.size() == 1);
  CHECK(d[0].label == "chair");
  CHECK(d[0].point_count == 1000);
  CHECK(d[0].confidence == doctest::Approx(0.75));
  const auto& v = out.get<fusion::ViewDecisions>("decisions").views.at(0);
  CHECK(v.view_label == "sofa");  // what the view alone said
  CHECK(v.label == "chair");
}

TEST_CASE("labels: arg-max, undecided on a tie, unknown when all scores are zero; new labels join the axis") {
  Rig r;
  r.frame(0, 0,
          {{Eigen::Vector3d(2, 0, 0.4), 100, scores(kLabels, {0.5f, 0.5f})},
           {Eigen::Vector3d(4, 0, 0.4), 100, scores(kLabels, {0, 0})},
           {Eigen::Vector3d(6, 0, 0.4), 100, scores({"lamp"}, {1})}});
  const SemanticMap m = r.frame(0, 0, {}).get<SemanticMap>("map");
  REQUIRE(m.objects.size() == 3);
  CHECK(m.objects[0].label == "undecided");
  CHECK(m.objects[1].label == "");
  CHECK(m.objects[2].label == "lamp");
  CHECK(m.objects[0].scores.labels == std::vector<std::string>{"chair", "sofa", "lamp"});
  const Json rep = r.h.node().report();
  CHECK(rep["objects"] == 3);
  const Json& objs = rep["by_sequence"]["run"]["objects"];
  CHECK(objs[0]["label"] == "undecided");
  CHECK(objs[0]["tied"] == Json::array({"chair", "sofa"}));
  CHECK(objs[1]["label"] == "unknown");
}

TEST_CASE("each sequence has its own map") {
  Rig r;
  r.frame(0, 0, {{Eigen::Vector3d(2, 0, 0.4), 100, scores(kLabels, {1, 0})}}, "a");
  const SemanticMap b =
      r.frame(0, 0, {{Eigen::Vector3d(2, 0, 0.4), 100, scores(kLabels, {0, 1})}}, "b").get<SemanticMap>("map");
  CHECK(b.sequence == "b");
  REQUIRE(b.objects.size() == 1);
  CHECK(b.objects[0].label == "sofa");
  CHECK(r.h.node().report()["sequences"] == 2);
  r.h.node().reset();
  CHECK(r.h.node().report()["sequences"] == 0);
}

TEST_CASE("bad input: no pose, scores not matching the segments") {
  NodeHarness h(test::plugin_registry(), "multiview.position");
  Frame f;  // no pose
  h.sample(sample("f0"));
  h.input("frame", Value::make(f))
      .input("segments", Value::make(Segments{}))
      .input("scores", Value::make(ScoresList{}));
  try {
    h.process();
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.node() == "multiview.position");
    CHECK(e.port() == "frame");
    CHECK(e.sample() == "f0");
  }
  const Frame g = posed_frame(0, 0);
  h.input("frame", Value::make(g)).input("segments", Value::make(Segments{candidate_at(g, {2, 0, 0}, 10)}));
  h.input("scores", Value::make(ScoresList{}));
  CHECK_THROWS_WITH_AS(h.process(), doctest::Contains("'scores' has 0 entries for 1 segments"), Error);
}
