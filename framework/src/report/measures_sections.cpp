// The measures of a run: eval.recognition (summary table, precision–recall curves, confusion
// heat maps, per-label and per-object tables, map objects), eval.segmentation (the Table 4.2
// layout and pixel confusion), and every node's results as a key/value table.
#include <algorithm>

#include "html.h"
#include "plots.h"
#include "run_sections.h"

namespace homesight::report {

namespace {

bool is_recognition(const RunData& run, const std::string& node) {
  const Json& r = run.node_results(node);
  if (run.type_of(node) == "eval.recognition") return r.is_object();
  return r.is_object() && r.contains("pr_curve") && r.contains("confusion") && r["confusion"].is_object() &&
         r["confusion"].contains("counts");
}

bool is_segmentation(const RunData& run, const std::string& node) {
  const Json& r = run.node_results(node);
  if (!r.is_object()) return false;
  if (run.type_of(node) == "eval.segmentation") return true;
  return r.contains("method") && r.contains("precision") && r["precision"].is_object() && r.contains("recall") &&
         r["recall"].is_object();
}

// r[a][b]... or null.
const Json& at_path(const Json& r, const std::vector<const char*>& path) {
  static const Json kNull;
  const Json* p = &r;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return kNull;
    p = &(*p)[k];
  }
  return *p;
}

bool has_path(const Json& r, const std::vector<const char*>& path) {
  const Json* p = &r;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return false;
    p = &(*p)[k];
  }
  return true;
}

std::string str(const Json& v) { return v.is_string() ? v.get<std::string>() : v.is_null() ? std::string() : v.dump(); }

// A confusion matrix of eval.recognition: {rows, columns, counts}.
bool read_confusion(const Json& c, Heatmap& h) {
  if (!c.is_object() || !c.contains("rows") || !c.contains("columns") || !c.contains("counts")) return false;
  if (!c["rows"].is_array() || !c["columns"].is_array() || !c["counts"].is_array()) return false;
  for (const auto& r : c["rows"]) h.rows.push_back(str(r));
  for (const auto& col : c["columns"]) h.columns.push_back(str(col));
  for (const auto& row : c["counts"]) {
    std::vector<double> v;
    if (row.is_array())
      for (const auto& x : row) v.push_back(x.is_number() ? x.get<double>() : 0.0);
    h.counts.push_back(std::move(v));
  }
  return !h.rows.empty() && !h.columns.empty();
}

// eval.segmentation's {truth: {answer: count}}.
bool read_nested_confusion(const Json& c, Heatmap& h) {
  if (!c.is_object() || c.empty()) return false;
  for (const auto& [truth, answers] : c.items()) {
    if (!answers.is_object()) return false;
    h.rows.push_back(truth);
    for (const auto& [a, v] : answers.items())
      if (std::find(h.columns.begin(), h.columns.end(), a) == h.columns.end()) h.columns.push_back(a);
  }
  for (const auto& [truth, answers] : c.items()) {
    std::vector<double> row;
    for (const auto& col : h.columns)
      row.push_back(answers.contains(col) && answers[col].is_number() ? answers[col].get<double>() : 0.0);
    h.counts.push_back(std::move(row));
  }
  h.row_title = "truth";
  h.column_title = "segmentation";
  return true;
}

struct Column {
  const char* label;
  std::vector<const char*> path;  // not an initializer_list: its array would not outlive the initialiser
};

}  // namespace

std::string recognition_section(const RunData& run) {
  std::vector<std::string> nodes;
  for (const auto& n : result_nodes(run))
    if (is_recognition(run, n)) nodes.push_back(n);
  if (nodes.empty()) return "";
  std::string out;

  // one summary row per evaluated classifier
  static const std::vector<Column> kColumns = {
      {"candidates", {"candidates"}},
      {"views", {"views"}},
      {"recall", {"recall"}},
      {"strict recall", {"strict_recall"}},
      {"ties", {"ties"}},
      {"avg labels", {"avg_labels"}},
      {"unknown", {"unknown"}},
      {"micro P", {"micro", "precision"}},
      {"micro R", {"micro", "recall"}},
      {"macro P", {"macro", "precision"}},
      {"macro R", {"macro", "recall"}},
      {"object recall", {"object_recall"}},
      {"PR area", {"pr_area"}},
      {"correct objects", {"correct_objects"}},
      {"map objects", {"map_objects"}},
      {"map precision", {"map_precision"}},
      {"map recall", {"map_recall"}},
  };
  std::vector<const Column*> present;  // a column when some node has the key (a null ratio too)
  for (const auto& c : kColumns)
    for (const auto& n : nodes)
      if (has_path(run.node_results(n), c.path)) {
        present.push_back(&c);
        break;
      }
  // a column per evaluated node, a row per measure (there are more measures than nodes)
  std::vector<std::string> header{"measure"};
  for (const auto& n : nodes) header.push_back("<a href=\"#rec-" + html_id(n) + "\">" + escape(n) + "</a>");
  Table summary(header, "measures");
  summary.numeric_from(1);
  for (const Column* c : present) {
    std::vector<std::string> row{escape(c->label)};
    for (const auto& n : nodes) row.push_back(format_value(at_path(run.node_results(n), c->path)));
    summary.row(row);
  }
  out += summary.html();

  // the precision–recall curves, all in one plot
  std::vector<PrSeries> series;
  for (const auto& n : nodes) {
    const Json& r = run.node_results(n);
    if (!r.contains("pr_curve") || !r["pr_curve"].is_array()) continue;
    PrSeries s;
    s.name = n;
    for (const auto& p : r["pr_curve"]) {
      if (!p.is_object()) continue;
      auto num = [&](const char* k) { return p.contains(k) && p[k].is_number() ? p[k].get<double>() : 0.0; };
      s.points.push_back({num("threshold"), num("precision"), num("recall")});
    }
    if (r.contains("pr_area") && r["pr_area"].is_number()) {
      s.has_area = true;
      s.area = r["pr_area"].get<double>();
    }
    series.push_back(std::move(s));
  }
  if (!series.empty()) {
    out +=
        "<h3>Precision–recall curves</h3>\n<p class=\"lead\">A candidate is accepted when its confidence is at "
        "least the threshold; AP is the area under the curve (docs/eval.md).</p>\n";
    out += pr_curve_svg(series, "pr-curves");
  }

  for (const auto& n : nodes) {
    const Json& r = run.node_results(n);
    out += "<h3 id=\"rec-" + html_id(n) + "\">" + node_heading(run, n) + "</h3>\n";
    Heatmap h;
    if (read_confusion(r.contains("confusion") ? r["confusion"] : Json(), h))
      out += heatmap_svg(h, "confusion-" + html_id(n));
    if (r.contains("per_label") && r["per_label"].is_object() && !r["per_label"].empty()) {
      Table t({"label", "TP", "FP", "FN", "precision", "recall"});
      t.numeric_from(1);
      for (const auto& [label, v] : r["per_label"].items())
        t.row({escape(label), format_value(at_path(v, {"tp"})), format_value(at_path(v, {"fp"})),
               format_value(at_path(v, {"fn"})), format_value(at_path(v, {"precision"})),
               format_value(at_path(v, {"recall"}))});
      out += "<details><summary>per label (" + std::to_string(r["per_label"].size()) + ")</summary>" + t.html() +
             "</details>\n";
    }
    if (r.contains("per_object") && r["per_object"].is_object() && !r["per_object"].empty()) {
      Table t({"object", "views", "right", "recall"});
      t.numeric_from(1);
      for (const auto& [label, v] : r["per_object"].items())
        t.row({escape(label), format_value(at_path(v, {"views"})), format_value(at_path(v, {"right"})),
               format_value(at_path(v, {"recall"}))});
      out += "<details><summary>per object (" + std::to_string(r["per_object"].size()) + ")</summary>" + t.html() +
             "</details>\n";
    }
    if (r.contains("map") && r["map"].is_array() && !r["map"].empty()) {
      Table t({"sequence", "id", "label", "truth", "correct"});
      for (const auto& m : r["map"]) {
        const Json& c = at_path(m, {"correct"});
        const bool ok = c.is_boolean() && c.get<bool>();
        t.row({format_value(at_path(m, {"sequence"})), format_value(at_path(m, {"id"})),
               format_value(at_path(m, {"label"})), format_value(at_path(m, {"truth"})),
               std::string("<span class=\"") + (ok ? "ok\">yes" : "bad\">no") + "</span>"});
      }
      out += "<details><summary>map objects (" + std::to_string(r["map"].size()) + ")</summary>" + t.html() +
             "</details>\n";
    }
  }
  return out;
}

std::string segmentation_section(const RunData& run) {
  std::vector<std::string> nodes;
  for (const auto& n : result_nodes(run))
    if (is_segmentation(run, n)) nodes.push_back(n);
  if (nodes.empty()) return "";
  // the classes, in first-appearance order
  std::vector<std::string> classes;
  for (const auto& n : nodes)
    for (const char* k : {"precision", "recall"}) {
      const Json& m = at_path(run.node_results(n), {k});
      if (m.is_object())
        for (const auto& [c, v] : m.items())
          if (std::find(classes.begin(), classes.end(), c) == classes.end()) classes.push_back(c);
    }
  std::string out =
      "<p class=\"lead\">Pixel-wise precision and recall per class (thesis Table 4.2); "
      "<em>in range</em>: only pixels within the segmentation's range.</p>\n";
  auto table = [&](bool in_range) {
    std::vector<std::string> header{"method"};
    for (const auto& c : classes) {
      header.push_back(escape(c) + " P");
      header.push_back(escape(c) + " R");
    }
    if (!in_range) header.insert(header.end(), {"ms / frame", "p95 ms"});
    Table t(header);
    t.numeric_from(1);
    for (const auto& n : nodes) {
      const Json& r = run.node_results(n);
      const Json& base = in_range ? at_path(r, {"in_range"}) : r;
      std::string method = r.contains("method") && r["method"].is_string() ? r["method"].get<std::string>() : n;
      std::vector<std::string> row{escape(method) +
                                   (method == n ? "" : " <span class=\"caption\">(" + escape(n) + ")</span>")};
      for (const auto& c : classes) {
        row.push_back(format_value(at_path(base, {"precision", c.c_str()})));
        row.push_back(format_value(at_path(base, {"recall", c.c_str()})));
      }
      if (!in_range) {
        row.push_back(format_value(at_path(r, {"ms_per_frame", "mean"})));
        row.push_back(format_value(at_path(r, {"ms_per_frame", "p95"})));
      }
      t.row(row);
    }
    return t.html();
  };
  out += table(false);
  bool any_in_range = false;
  for (const auto& n : nodes) any_in_range |= at_path(run.node_results(n), {"in_range"}).is_object();
  if (any_in_range) out += "<h3>In range</h3>\n" + table(true);
  std::string maps;
  for (const auto& n : nodes) {
    Heatmap h;
    if (!read_nested_confusion(at_path(run.node_results(n), {"confusion"}), h)) continue;
    maps += "<div class=\"figure\"><div class=\"caption\">" + node_heading(run, n) + "</div>" +
            heatmap_svg(h, "seg-confusion-" + html_id(n)) + "</div>\n";
  }
  if (!maps.empty()) out += "<h3>Pixel confusion</h3>\n" + maps;
  return out;
}

namespace {

void flatten(const Json& v, const std::string& key, int depth, Table& t) {
  if (v.is_object() && depth < 2 && !v.empty()) {
    for (const auto& [k, sub] : v.items()) flatten(sub, key.empty() ? k : key + "." + k, depth + 1, t);
    return;
  }
  std::string cell;
  if (v.is_object()) {
    cell = "<span class=\"caption\">{" + std::to_string(v.size()) + " keys}</span>";
  } else if (v.is_array()) {
    bool scalars = v.size() <= 8;
    for (const auto& x : v) scalars &= x.is_primitive();
    if (scalars) {
      cell = "[";
      for (std::size_t k = 0; k < v.size(); ++k) cell += (k ? ", " : "") + format_value(v[k]);
      cell += "]";
    } else {
      cell = "<span class=\"caption\">[" + std::to_string(v.size()) + " items]</span>";
    }
  } else {
    cell = format_value(v);
  }
  t.row({escape(key), cell});
}

}  // namespace

std::string measures_section(const RunData& run) {
  std::string out;
  const auto nodes = result_nodes(run);
  for (const auto& n : nodes) {
    const Json& r = run.node_results(n);
    if (r.is_object() && r.empty()) continue;
    Table t({"key", "value"}, "kv");
    flatten(r, "", 0, t);
    out += "<details><summary>" + node_heading(run, n) + "</summary>" + t.html() + "</details>\n";
  }
  if (out.empty()) return "";
  return "<p class=\"lead\">Every node's results (results.json, <code>nodes.&lt;node&gt;</code>) to depth 2.</p>\n" +
         out;
}

}  // namespace homesight::report
