#include "recognition_metrics.h"

#include <algorithm>
#include <set>

#include "homesight/error.h"
#include "homesight/kernels/label_counts.h"

namespace homesight::eval {

namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

Json ratio(double num, double den) { return den > 0 ? Json(num / den) : Json(nullptr); }

// A view takes part in the per-view measures when it shows an object, or when background
// answers are counted.
bool counted(const RecognitionView& v, bool count_background) { return !v.truth.empty() || count_background; }

bool right(const RecognitionView& v) { return !v.truth.empty() && contains(v.answer, v.truth); }

}  // namespace

std::vector<PrPoint> pr_curve(const std::vector<RecognitionView>& views, bool count_background) {
  // A view is accepted at threshold t when it has an answer and its confidence is >= t.
  std::size_t objects = 0;
  std::vector<std::pair<double, bool>> answered;  // confidence, right
  for (const auto& v : views) {
    if (!v.truth.empty()) ++objects;
    if (!counted(v, count_background) || v.answer.empty()) continue;
    answered.emplace_back(v.confidence, right(v));
  }
  std::sort(answered.begin(), answered.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<PrPoint> curve;
  std::size_t accepted = 0, hits = 0;
  for (std::size_t i = 0; i < answered.size(); ++i) {
    ++accepted;
    hits += answered[i].second ? 1 : 0;
    // One point per distinct threshold: after the last view with this confidence.
    if (i + 1 < answered.size() && answered[i + 1].first == answered[i].first) continue;
    PrPoint p;
    p.threshold = answered[i].first;
    p.precision = double(hits) / double(accepted);
    p.recall = objects ? double(hits) / double(objects) : 0.0;
    curve.push_back(p);
  }
  return curve;
}

double pr_area(const std::vector<PrPoint>& curve) {
  // Thesis §3.5: the area under the precision–recall curve, taken as the step-wise sum
  // Σ (R_k − R_{k−1}) P_k over thresholds in decreasing order (R_0 = 0), i.e. average precision.
  double area = 0, last_recall = 0;
  for (const auto& p : curve) {
    area += (p.recall - last_recall) * p.precision;
    last_recall = p.recall;
  }
  return area;
}

Json recognition_measures(const std::vector<RecognitionView>& views, const std::vector<std::string>& label_set,
                          const RecognitionOptions& options) {
  const bool bg = options.count_background;
  std::size_t objects = 0, background = 0, hits = 0, strict = 0, ties = 0, unknown = 0, labels = 0;
  for (const auto& v : views) {
    if (v.truth.empty()) {
      ++background;
      continue;
    }
    ++objects;
    // Thesis §6.4.2: a true positive is an answer that contains the right label (recall);
    // strict_recall asks for the right label alone; ties, unknown and avg_labels describe how
    // many labels the answers hold.
    hits += right(v) ? 1 : 0;
    strict += v.answer.size() == 1 && v.answer.front() == v.truth ? 1 : 0;
    ties += v.answer.size() > 1 ? 1 : 0;
    unknown += v.answer.empty() ? 1 : 0;
    labels += v.answer.size();
  }

  // The label universe: the label set, then true and answered labels it lacks, sorted.
  std::vector<std::string> universe = label_set;
  std::set<std::string> extra;
  for (const auto& v : views) {
    if (!v.truth.empty() && !contains(universe, v.truth)) extra.insert(v.truth);
    if (counted(v, bg))
      for (const auto& a : v.answer)
        if (!contains(universe, a)) extra.insert(a);
  }
  universe.insert(universe.end(), extra.begin(), extra.end());

  // Thesis §3.5, eq. 3.10–3.15: per label c, TP_c (views of c answered with c), FP_c (views of
  // another object — or background, when counted — answered with c), FN_c (views of c whose
  // answer lacks c); precision_c = TP_c / (TP_c + FP_c), recall_c = TP_c / (TP_c + FN_c);
  // micro averages pool the counts (ΣTP / Σ(TP + FP), ΣTP / Σ(TP + FN)), macro averages are the
  // mean of the per-label values over the labels where they are defined.
  struct Counts {
    std::size_t tp = 0, fp = 0, fn = 0;
  };
  std::map<std::string, Counts> per;
  for (const auto& c : universe) per[c];
  for (const auto& v : views) {
    if (!counted(v, bg)) continue;
    for (const auto& a : v.answer) (a == v.truth ? per[a].tp : per[a].fp) += 1;
    if (!v.truth.empty() && !contains(v.answer, v.truth)) per[v.truth].fn += 1;
  }
  std::size_t tp = 0, fp = 0, fn = 0;
  double macro_p = 0, macro_r = 0;
  std::size_t n_p = 0, n_r = 0;
  Json per_label = Json::object();
  for (const auto& c : universe) {
    const Counts& k = per[c];
    tp += k.tp, fp += k.fp, fn += k.fn;
    const Json p = ratio(double(k.tp), double(k.tp + k.fp)), r = ratio(double(k.tp), double(k.tp + k.fn));
    if (!p.is_null()) macro_p += p.get<double>(), ++n_p;
    if (!r.is_null()) macro_r += r.get<double>(), ++n_r;
    per_label[c] = {{"tp", k.tp}, {"fp", k.fp}, {"fn", k.fn}, {"precision", p}, {"recall", r}};
  }

  // Per object (by true label): views, views answered right, recall; object_recall = share of the
  // objects with at least one right view.
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_object;  // views, right
  for (const auto& v : views) {
    if (v.truth.empty()) continue;
    auto& o = by_object[v.truth];
    ++o.first;
    o.second += right(v) ? 1 : 0;
  }
  Json per_object = Json::object();
  std::size_t seen_right = 0;
  for (const auto& [name, o] : by_object) {
    per_object[name] = {{"views", o.first}, {"right", o.second}, {"recall", ratio(double(o.second), double(o.first))}};
    seen_right += o.second > 0 ? 1 : 0;
  }

  // Confusion: rows = true labels (+ background), columns = the single answered label, "tie"
  // (several labels) or "unknown" (none).
  std::vector<std::string> rows;
  for (const auto& [name, o] : by_object) rows.push_back(name);
  if (bg && background) rows.push_back("background");
  std::vector<std::string> columns = universe;
  columns.push_back("tie");
  columns.push_back("unknown");
  std::vector<std::vector<std::size_t>> matrix(rows.size(), std::vector<std::size_t>(columns.size(), 0));
  for (const auto& v : views) {
    if (!counted(v, bg)) continue;
    const std::string row = v.truth.empty() ? "background" : v.truth;
    const std::size_t r = std::size_t(std::find(rows.begin(), rows.end(), row) - rows.begin());
    const std::string col = v.answer.empty() ? "unknown" : v.answer.size() > 1 ? "tie" : v.answer.front();
    const std::size_t c = std::size_t(std::find(columns.begin(), columns.end(), col) - columns.begin());
    if (r < rows.size() && c < columns.size()) ++matrix[r][c];
  }

  const std::vector<PrPoint> curve = pr_curve(views, bg);
  Json curve_json = Json::array();
  for (const auto& p : curve)
    curve_json.push_back({{"threshold", p.threshold}, {"precision", p.precision}, {"recall", p.recall}});

  const double n = double(objects);
  return Json{
      {"candidates", views.size()},
      {"views", objects},
      {"background", background},
      {"recall", ratio(double(hits), n)},
      {"strict_recall", ratio(double(strict), n)},
      {"ties", ratio(double(ties), n)},
      {"avg_labels", ratio(double(labels), n)},
      {"unknown", ratio(double(unknown), n)},
      {"micro", {{"precision", ratio(double(tp), double(tp + fp))}, {"recall", ratio(double(tp), double(tp + fn))}}},
      {"macro",
       {{"precision", n_p ? Json(macro_p / double(n_p)) : Json(nullptr)},
        {"recall", n_r ? Json(macro_r / double(n_r)) : Json(nullptr)}}},
      {"objects", by_object.size()},
      {"object_recall", ratio(double(seen_right), double(by_object.size()))},
      {"pr_area", curve.empty() ? Json(nullptr) : Json(pr_area(curve))},
      {"counts", {{"right", hits}, {"strict", strict}, {"ties", ties}, {"unknown", unknown}, {"labels", labels}}},
      {"per_label", per_label},
      {"per_object", per_object},
      {"confusion", {{"rows", rows}, {"columns", columns}, {"counts", matrix}}},
      {"pr_curve", curve_json},
  };
}

Json map_measures(const std::vector<MapObjectTruth>& objects) {
  // Each map object's true object: the majority of its candidates' true labels (a tie goes to
  // the first label in sorted order; background counts like a label, as "").
  std::set<std::pair<std::string, std::string>> seen, found;  // (sequence, true label)
  std::size_t correct = 0, labelled = 0;
  Json list = Json::array();
  for (const auto& o : objects) {
    std::string truth;
    std::size_t most = 0;
    for (const auto& [label, n] : o.truth_votes) {
      if (!label.empty()) seen.insert({o.sequence, label});
      if (n > most) most = n, truth = label;
    }
    const bool decided = !o.label.empty() && o.label != "undecided";
    const bool ok = decided && !truth.empty() && o.label == truth;
    labelled += decided;
    if (ok) {
      ++correct;
      found.insert({o.sequence, truth});
    }
    list.push_back({{"sequence", o.sequence},
                    {"id", o.id},
                    {"label", o.label.empty() ? "unknown" : o.label},
                    {"truth", truth.empty() ? "background" : truth},
                    {"correct", ok}});
  }
  return Json{{"correct_objects", correct},
              {"map_objects", objects.size()},
              {"labelled_objects", labelled},
              // Of the labels the map shows: objects left unknown claim nothing.
              {"map_precision", ratio(double(correct), double(labelled))},
              {"true_objects", seen.size()},
              {"map_recall", ratio(double(found.size()), double(seen.size()))},
              {"objects", list}};
}

int majority_object(const Frame& frame, const Segment& segment) {
  if (frame.instance_labels.empty())
    throw data_error("the frame has no instance image (instance_labels): eval.recognition needs ground truth");
  const kernels::LabelCounts counts = kernels::count_labels(frame.instance_labels, segment.indices);
  if (counts.outside)
    throw data_error("segment index " + std::to_string(counts.first_outside) +
                     " is outside the frame's instance image (" + std::to_string(frame.instance_labels.size()) +
                     " pixels)");
  int best = 0;
  std::size_t most = 0;
  for (const kernels::LabelCount& c : counts.labels)
    if (c.count > most) most = c.count, best = c.label;  // ascending labels: a tie keeps the lower instance
  return best - 1;
}

std::string object_name(int id, const Frame& frame, const Json& meta) {
  auto find_in = [&](const Json& list) -> std::string {
    if (!list.is_array()) return "";
    for (const Json& o : list)
      if (o.is_object() && o.contains("id") && o["id"].is_number_integer() && o["id"].get<int>() == id &&
          o.contains("name") && o["name"].is_string())
        return o["name"].get<std::string>();
    return "";
  };
  if (meta.is_object()) {
    if (meta.contains("objects"))
      if (auto n = find_in(meta["objects"]); !n.empty()) return n;
    if (meta.contains("meta") && meta["meta"].is_object() && meta["meta"].contains("objects"))
      if (auto n = find_in(meta["meta"]["objects"]); !n.empty()) return n;
  }
  if (frame.object_id == id && !frame.object_label.empty()) return frame.object_label;
  return "object " + std::to_string(id);
}

}  // namespace homesight::eval
