// The recognition measures (plugins/eval/src/recognition_metrics.h) on hand-made views whose
// every number is worked out in the comments.
#include "algorithms/recognition_metrics.h"
#include "test_support.h"

using namespace homesight;
using namespace homesight::eval;

namespace {

RecognitionView view(std::string truth, std::vector<std::string> answer, double confidence) {
  return RecognitionView{std::move(truth), std::move(answer), confidence};
}

// Label set {A, B, C}; six object views and one background view.
//   v1 A → {A}      0.9  right, strict
//   v2 A → {A,B,C}  0.8  right, a tie
//   v3 A → {}       0.0  unknown
//   v4 B → {A}      0.7  wrong
//   v5 B → {B}      0.6  right, strict
//   v6 C → {B}      0.5  wrong
//   v7 background → {C} 0.95
std::vector<RecognitionView> views() {
  return {view("A", {"A"}, 0.9), view("A", {"A", "B", "C"}, 0.8), view("A", {}, 0.0),   view("B", {"A"}, 0.7),
          view("B", {"B"}, 0.6), view("C", {"B"}, 0.5),           view("", {"C"}, 0.95)};
}
const std::vector<std::string> kLabels{"A", "B", "C"};

double num(const Json& j) { return j.get<double>(); }

}  // namespace

TEST_CASE("recall, strict_recall, ties, avg_labels and unknown over the object views (§6.4.2)") {
  const Json r = recognition_measures(views(), kLabels);
  CHECK(r["candidates"] == 7);
  CHECK(r["views"] == 6);
  CHECK(r["background"] == 1);
  CHECK(num(r["recall"]) == doctest::Approx(3.0 / 6));         // v1, v2, v5
  CHECK(num(r["strict_recall"]) == doctest::Approx(2.0 / 6));  // v1, v5
  CHECK(num(r["ties"]) == doctest::Approx(1.0 / 6));           // v2
  CHECK(num(r["unknown"]) == doctest::Approx(1.0 / 6));        // v3
  CHECK(num(r["avg_labels"]) == doctest::Approx(7.0 / 6));     // 1 + 3 + 0 + 1 + 1 + 1
  CHECK(r["counts"] == Json{{"right", 3}, {"strict", 2}, {"ties", 1}, {"unknown", 1}, {"labels", 7}});
}

TEST_CASE("micro and macro precision and recall (§3.5, eq. 3.10-3.15)") {
  const Json r = recognition_measures(views(), kLabels);
  // A: TP v1 v2, FP v4, FN v3.  B: TP v5, FP v2 v6, FN v4.  C: TP -, FP v2, FN v6.
  CHECK(r["per_label"]["A"]["tp"] == 2);
  CHECK(r["per_label"]["A"]["fp"] == 1);
  CHECK(r["per_label"]["A"]["fn"] == 1);
  CHECK(num(r["per_label"]["A"]["precision"]) == doctest::Approx(2.0 / 3));
  CHECK(num(r["per_label"]["A"]["recall"]) == doctest::Approx(2.0 / 3));
  CHECK(r["per_label"]["B"] == Json{{"tp", 1}, {"fp", 2}, {"fn", 1}, {"precision", 1.0 / 3}, {"recall", 0.5}});
  CHECK(r["per_label"]["C"] == Json{{"tp", 0}, {"fp", 1}, {"fn", 1}, {"precision", 0.0}, {"recall", 0.0}});
  CHECK(num(r["micro"]["precision"]) == doctest::Approx(3.0 / 7));  // ΣTP / Σ(TP + FP)
  CHECK(num(r["micro"]["recall"]) == doctest::Approx(3.0 / 6));     // ΣTP / Σ(TP + FN) = recall
  CHECK(num(r["macro"]["precision"]) == doctest::Approx((2.0 / 3 + 1.0 / 3 + 0) / 3));
  CHECK(num(r["macro"]["recall"]) == doctest::Approx((2.0 / 3 + 0.5 + 0) / 3));

  // Counting the background view: its answer C is one more false positive of C.
  const Json b = recognition_measures(views(), kLabels, RecognitionOptions{true});
  CHECK(b["per_label"]["C"]["fp"] == 2);
  CHECK(num(b["micro"]["precision"]) == doctest::Approx(3.0 / 8));
  CHECK(num(b["micro"]["recall"]) == doctest::Approx(3.0 / 6));  // recall is about objects only
  CHECK(num(b["recall"]) == doctest::Approx(3.0 / 6));
}

TEST_CASE("precision is undefined (null) for a label nobody answered; macro averages skip it") {
  const Json r = recognition_measures({view("A", {"A"}, 1), view("B", {"A"}, 1)}, {"A", "B", "D"});
  CHECK(r["per_label"]["B"]["precision"].is_null());  // never answered
  CHECK(r["per_label"]["D"]["precision"].is_null());
  CHECK(r["per_label"]["D"]["recall"].is_null());                      // never true
  CHECK(num(r["macro"]["precision"]) == doctest::Approx(0.5));         // A only: 1 / 2
  CHECK(num(r["macro"]["recall"]) == doctest::Approx((1.0 + 0) / 2));  // A 1, B 0
  const Json empty = recognition_measures({}, {});
  CHECK(empty["recall"].is_null());
  CHECK(empty["micro"]["precision"].is_null());
  CHECK(empty["pr_area"].is_null());
  CHECK(empty["object_recall"].is_null());
}

TEST_CASE("per-object recall and object_recall") {
  const Json r = recognition_measures(views(), kLabels);
  CHECK(r["per_object"]["A"] == Json{{"views", 3}, {"right", 2}, {"recall", 2.0 / 3}});
  CHECK(r["per_object"]["B"] == Json{{"views", 2}, {"right", 1}, {"recall", 0.5}});
  CHECK(r["per_object"]["C"] == Json{{"views", 1}, {"right", 0}, {"recall", 0.0}});
  CHECK_FALSE(r["per_object"].contains(""));
  CHECK(r["objects"] == 3);
  CHECK(num(r["object_recall"]) == doctest::Approx(2.0 / 3));  // A and B have a right view
}

TEST_CASE("the confusion matrix: true label rows; the single answer, tie or unknown as columns") {
  const Json r = recognition_measures(views(), kLabels);
  CHECK(r["confusion"]["rows"] == Json::array({"A", "B", "C"}));
  CHECK(r["confusion"]["columns"] == Json::array({"A", "B", "C", "tie", "unknown"}));
  CHECK(r["confusion"]["counts"] ==
        Json::array({Json::array({1, 0, 0, 1, 1}), Json::array({1, 1, 0, 0, 0}), Json::array({0, 1, 0, 0, 0})}));
  const Json b = recognition_measures(views(), kLabels, RecognitionOptions{true});
  CHECK(b["confusion"]["rows"] == Json::array({"A", "B", "C", "background"}));
  CHECK(b["confusion"]["counts"][3] == Json::array({0, 0, 1, 0, 0}));
  // A label outside the label set still gets a column (after the set, sorted).
  const Json x = recognition_measures({view("Z", {"Y"}, 1)}, {"A"});
  CHECK(x["confusion"]["columns"] == Json::array({"A", "Y", "Z", "tie", "unknown"}));
}

TEST_CASE("the precision-recall curve over the confidence threshold and its area") {
  // Answered object views by confidence: v1 .9 right, v2 .8 right, v4 .7 wrong, v5 .6 right, v6 .5 wrong.
  const auto curve = pr_curve(views(), false);
  REQUIRE(curve.size() == 5);
  const double P[] = {1.0, 1.0, 2.0 / 3, 3.0 / 4, 3.0 / 5}, R[] = {1.0 / 6, 2.0 / 6, 2.0 / 6, 3.0 / 6, 3.0 / 6};
  const double T[] = {0.9, 0.8, 0.7, 0.6, 0.5};
  for (int i = 0; i < 5; ++i) {
    CHECK(curve[std::size_t(i)].threshold == doctest::Approx(T[i]));
    CHECK(curve[std::size_t(i)].precision == doctest::Approx(P[i]));
    CHECK(curve[std::size_t(i)].recall == doctest::Approx(R[i]));
  }
  // Σ (R_k − R_{k−1}) P_k = 1/6 + 1/6 + 0 + 1/6 · 3/4 + 0.
  CHECK(pr_area(curve) == doctest::Approx(11.0 / 24));
  const Json r = recognition_measures(views(), kLabels);
  CHECK(num(r["pr_area"]) == doctest::Approx(11.0 / 24));
  REQUIRE(r["pr_curve"].size() == 5);
  CHECK(num(r["pr_curve"][2]["precision"]) == doctest::Approx(2.0 / 3));

  // With the background view (0.95, wrong) first: 0/1, then 1/2, 2/3, 2/4, 3/5, 3/6.
  const auto b = pr_curve(views(), true);
  REQUIRE(b.size() == 6);
  CHECK(b[0].precision == 0.0);
  CHECK(b[0].recall == 0.0);
  CHECK(pr_area(b) == doctest::Approx((0.5 + 2.0 / 3 + 3.0 / 5) / 6));

  // Equal confidences are one threshold: a knn 0/1 answer gives a single point.
  const auto knn = pr_curve({view("A", {"A"}, 1), view("B", {"A"}, 1), view("C", {}, 0), view("C", {"C"}, 1)}, false);
  REQUIRE(knn.size() == 1);
  CHECK(knn[0].threshold == 1.0);
  CHECK(knn[0].precision == doctest::Approx(2.0 / 3));
  CHECK(knn[0].recall == doctest::Approx(2.0 / 4));
  CHECK(pr_area(knn) == doctest::Approx(2.0 / 3 * 2.0 / 4));
}

TEST_CASE("map measures: correct_objects are decided map objects whose majority truth they name") {
  auto obj = [](std::string seq, int id, std::string label, std::map<std::string, std::size_t> votes) {
    MapObjectTruth o;
    o.sequence = std::move(seq);
    o.id = id;
    o.label = std::move(label);
    o.truth_votes = std::move(votes);
    return o;
  };
  const Json m = map_measures({
      obj("s", 0, "A", {{"A", 3}, {"", 1}}),   // right
      obj("s", 1, "undecided", {{"B", 2}}),    // a tie is not an answer
      obj("s", 2, "B", {{"", 3}, {"B", 1}}),   // mostly background: wrong
      obj("s", 3, "C", {{"B", 1}, {"C", 1}}),  // a truth tie goes to the first label (B): wrong
      obj("s", 4, "", {{"C", 2}}),             // unknown
      obj("t", 0, "A", {{"A", 1}}),            // right, in another sequence
  });
  CHECK(m["correct_objects"] == 2);
  CHECK(m["map_objects"] == 6);
  CHECK(m["labelled_objects"] == 4);  // the tie and the unknown object claim nothing
  CHECK(num(m["map_precision"]) == doctest::Approx(2.0 / 4));
  CHECK(m["true_objects"] == 4);  // (s, A), (s, B), (s, C), (t, A)
  CHECK(num(m["map_recall"]) == doctest::Approx(2.0 / 4));
  CHECK(m["objects"][2] ==
        Json{{"sequence", "s"}, {"id", 2}, {"label", "B"}, {"truth", "background"}, {"correct", false}});
  CHECK(m["objects"][4]["label"] == "unknown");
  CHECK(m["objects"][0]["correct"] == true);
}

TEST_CASE("a candidate's true object is the majority instance of its pixels") {
  Frame f;
  f.instance_labels = {0, 0, 3, 3, 3, 2};  // instance k = object k - 1
  auto seg = [](std::vector<int> idx) {
    Segment s;
    s.indices = std::move(idx);
    return s;
  };
  CHECK(majority_object(f, seg({0, 2, 3, 4})) == 2);
  CHECK(majority_object(f, seg({0, 1, 5})) == -1);  // mostly background
  CHECK(majority_object(f, seg({0, 5})) == -1);     // a tie goes to the lower instance (background)
  CHECK(majority_object(f, seg({5, 2})) == 1);      // instance 2 before 3
  CHECK(majority_object(f, seg({})) == -1);
  CHECK_THROWS_WITH(majority_object(f, seg({6})), doctest::Contains("outside the frame's instance image"));
  Frame none;
  CHECK_THROWS_WITH(majority_object(none, seg({0})), doctest::Contains("no instance image"));

  Frame g;
  g.object_id = 1;
  g.object_label = "mug";
  CHECK(object_name(2, g, Json{{"objects", {{{"id", 2}, {"name", "cup"}}}}}) == "cup");
  CHECK(object_name(2, g, Json{{"meta", {{"objects", {{{"id", 2}, {"name", "bowl"}}}}}}}) == "bowl");
  CHECK(object_name(1, g, Json::object()) == "mug");
  CHECK(object_name(5, g, nullptr) == "object 5");
}
