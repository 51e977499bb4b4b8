// The report of a sweep directory (docs/sweeps.md): what was swept, the table (table.csv) with
// a link per point to its run directory's report, a bar chart per measure that varies over the
// points, and each point's status and time (point.json).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "homesight/error.h"
#include "html.h"
#include "inputs.h"
#include "page.h"
#include "plots.h"
#include "report.h"

namespace fs = std::filesystem;

namespace homesight::report {

namespace {

constexpr std::size_t kMaxCharts = 6;

// The link from the report's directory to a file of the sweep.
std::string link(const std::string& link_base, const std::string& target) {
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(fs::absolute(link_base, ec), ec);
  const fs::path to = fs::weakly_canonical(fs::absolute(target, ec), ec);
  fs::path rel = to.lexically_relative(base);
  if (rel.empty()) rel = to;
  std::string s = rel.generic_string();
  // A URL path: escape what would end or confuse it.
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || std::string("/._-~").find(char(c)) != std::string::npos) {
      out += char(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == 0 && std::isfinite(v);
}

std::string status_cell(const std::string& s) {
  const char* cls = s == "ok" ? "ok" : "bad";
  return "<span class=\"" + std::string(cls) + "\">" + escape(s) + "</span>";
}

}  // namespace

std::string sweep_report(const std::string& sweep_dir, const std::string& link_base,
                         std::vector<std::string>& warnings) {
  const std::string manifest_path = sweep_dir + "/sweep.json";
  const Json m = read_json(manifest_path);
  if (!m.is_object() || !m.contains("points") || !m["points"].is_array())
    throw data_error("not a homesight sweep manifest (no 'points')").at(SourceLocation{manifest_path, 0, 0});
  const std::string name = m.value("pipeline", fs::path(sweep_dir).filename().string());
  Page page("homesight sweep: " + name);

  // what was swept
  struct PointInfo {
    std::size_t index = 0;
    std::string id, params, dir;
    Json record;
  };
  std::vector<PointInfo> points;
  std::map<std::string, std::size_t> by_index;
  for (const auto& p : m["points"]) {
    if (!p.is_object()) continue;
    PointInfo pi;
    pi.index = p.value("index", std::size_t(points.size()));
    pi.id = p.value("id", std::string());
    if (p.contains("assignments") && p["assignments"].is_array())
      for (const auto& kv : p["assignments"])
        if (kv.is_array() && kv.size() == 2 && kv[0].is_string() && kv[1].is_string())
          pi.params += (pi.params.empty() ? "" : " ") + kv[0].get<std::string>() + "=" + kv[1].get<std::string>();
    pi.dir = sweep_dir + "/points/" + pi.id;
    const std::string rec = pi.dir + "/point.json";
    if (!pi.id.empty() && file_exists(rec)) {
      try {
        pi.record = read_json(rec);
      } catch (const Error& e) {
        warnings.push_back(e.describe());
      }
    }
    by_index[std::to_string(pi.index)] = points.size();
    points.push_back(std::move(pi));
  }
  auto point_link = [&](const PointInfo& p, const std::string& text) {
    std::string target = p.dir + "/report.html";
    if (!file_exists(target)) target = p.dir + "/results.json";
    if (!file_exists(target)) return escape(text);
    return "<a href=\"" + escape(link(link_base, target)) + "\">" + escape(text) + "</a>";
  };

  {
    Table t({"", ""}, "kv");
    t.row({"sweep directory", "<code>" + escape(sweep_dir) + "</code>"});
    if (m.contains("pipeline_file")) t.row({"pipeline", "<code>" + format_value(m["pipeline_file"]) + "</code>"});
    if (m.contains("axes") && m["axes"].is_array())
      for (const auto& a : m["axes"]) {
        if (!a.is_object()) continue;
        std::string values;
        if (a.contains("values") && a["values"].is_array())
          for (const auto& v : a["values"])
            values += (values.empty() ? "" : ", ") + (v.is_string() ? v.get<std::string>() : v.dump());
        t.row({a.value("zip", false) ? "--zip" : "--grid",
               "<code>" + escape(a.value("target", std::string("?"))) + "</code> = " + escape(values)});
      }
    for (const char* k : {"sets", "vars"})
      if (m.contains(k) && m[k].is_array())
        for (const auto& v : m[k])
          t.row(
              {std::string("--") + (k == std::string("sets") ? "set" : "var"), "<code>" + format_value(v) + "</code>"});
    std::size_t finished = 0;
    std::map<std::string, std::size_t> statuses;
    for (const auto& p : points)
      if (p.record.is_object()) ++finished, ++statuses[p.record.value("status", std::string("?"))];
    std::string st = std::to_string(finished) + " of " + std::to_string(points.size()) + " finished";
    for (const auto& [s, c] : statuses) st += ", " + std::to_string(c) + " " + s;
    t.row({"points", escape(st)});
    page.section("overview", "Sweep", t.html());
  }

  // the table
  std::string text;
  std::vector<std::vector<std::string>> rows;
  if (read_bytes(sweep_dir + "/table.csv", text)) rows = parse_csv(text);
  if (rows.size() >= 1) {
    const auto& header = rows[0];
    const std::size_t status_col = std::find(header.begin(), header.end(), "status") - header.begin();
    auto cell = [&](std::size_t r, std::size_t c) -> std::string {
      const std::string v = c < rows[r].size() ? rows[r][c] : "";
      if (c == 0) {
        auto it = by_index.find(v);
        return it == by_index.end() ? escape(v) : point_link(points[it->second], v);
      }
      if (c == status_col) return status_cell(v);
      double d;
      return parse_number(v, d) ? format_number(d) : escape(v);
    };
    std::string body =
        "<p class=\"lead\">table.csv: one row per finished point (numbers to 4 significant digits; "
        "the point links to its run).</p>\n";
    const bool transpose = header.size() > 12 && rows.size() <= 9;
    if (!transpose) {
      std::vector<std::string> h;
      for (const auto& x : header) h.push_back(escape(x));
      Table t(h);
      t.numeric_from(status_col < header.size() ? status_col + 1 : header.size());
      for (std::size_t r = 1; r < rows.size(); ++r) {
        std::vector<std::string> cells;
        for (std::size_t c = 0; c < header.size(); ++c) cells.push_back(cell(r, c));
        t.row(cells);
      }
      body += "<div style=\"overflow-x:auto\">" + t.html() + "</div>";
    } else {
      std::vector<std::string> h{escape(header[0])};
      for (std::size_t r = 1; r < rows.size(); ++r) h.push_back(cell(r, 0));
      Table t(h);
      t.numeric_from(1);
      for (std::size_t c = 1; c < header.size(); ++c) {
        std::vector<std::string> cells{"<code>" + escape(header[c]) + "</code>"};
        for (std::size_t r = 1; r < rows.size(); ++r) cells.push_back(cell(r, c));
        t.row(cells);
      }
      body += "<p class=\"caption\">(transposed: a column per point)</p>\n<div style=\"overflow-x:auto\">" + t.html() +
              "</div>";
    }
    page.section("table", "Table", body);

    // a bar chart per measure that varies over the points (else the first measures)
    std::vector<std::size_t> varying;
    for (std::size_t c = status_col + 1; c < header.size() && status_col < header.size(); ++c) {
      if (header[c] == "samples" || header[c] == "failed") continue;
      bool all = rows.size() > 1;
      double lo = INFINITY, hi = -INFINITY;
      for (std::size_t r = 1; r < rows.size(); ++r) {
        double d;
        if (c >= rows[r].size() || !parse_number(rows[r][c], d)) {
          all = false;
          break;
        }
        lo = std::min(lo, d), hi = std::max(hi, d);
      }
      if (!all) continue;
      if (hi > lo) varying.push_back(c);
    }
    std::vector<std::size_t> charted = varying;
    if (charted.size() > kMaxCharts) charted.resize(kMaxCharts);
    std::string charts;
    for (std::size_t c : charted) {
      std::vector<Bar> bars;
      for (std::size_t r = 1; r < rows.size(); ++r) {
        double d = 0;
        parse_number(rows[r][c], d);
        auto it = by_index.find(rows[r][0]);
        bars.push_back({"point " + rows[r][0], d, it == by_index.end() ? "" : points[it->second].params});
      }
      charts += "<h3><code>" + escape(header[c]) + "</code></h3>\n" +
                bar_chart_svg(bars, "", "measure-" + html_id(header[c]), header[c]);
    }
    if (!charts.empty()) {
      const std::string lead =
          "The measures that vary over the points" +
          std::string(varying.size() > kMaxCharts
                          ? " (the first " + std::to_string(kMaxCharts) + " of " + std::to_string(varying.size()) + ")"
                          : "") +
          ":";
      page.section("plots", "Measures over the points", "<p class=\"lead\">" + escape(lead) + "</p>\n" + charts);
    } else if (rows.size() > 2) {
      page.section("plots", "Measures over the points", "<p class=\"lead\">No measure varies over the points.</p>\n");
    }
  } else {
    warnings.push_back(sweep_dir + "/table.csv: missing or empty (no point finished yet?)");
  }

  // the points
  Table t({"point", "id", "parameters", "status", "samples", "failed", "seconds", "error"});
  t.numeric_from(4);
  std::vector<Bar> seconds;
  for (const auto& p : points) {
    const Json& r = p.record;
    const bool done = r.is_object();
    auto num = [&](const char* k) { return done && r.contains(k) ? format_value(r[k]) : std::string(); };
    t.row({point_link(p, std::to_string(p.index)), "<code>" + escape(p.id) + "</code>",
           "<code>" + escape(p.params) + "</code>",
           done ? status_cell(r.value("status", std::string("?"))) : "<span class=\"caption\">not finished</span>",
           num("samples"), num("failed"), num("seconds"),
           done && r.contains("error") ? "<code>" + format_value(r["error"]) + "</code>" : ""});
    if (done && r.contains("seconds") && r["seconds"].is_number())
      seconds.push_back({"point " + std::to_string(p.index), r["seconds"].get<double>(), p.params});
  }
  std::string body = t.html();
  if (!seconds.empty())
    body += "<h3>Time per point</h3>\n" + bar_chart_svg(seconds, "s", "point-seconds", "seconds per point");
  page.section("points", "Points", body);
  for (const auto& w : warnings) page.notice(w);
  return page.html();
}

}  // namespace homesight::report
