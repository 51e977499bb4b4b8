// The report of a run directory: reads its files, then puts the sections together (report.h).
#include <filesystem>

#include "homesight/error.h"
#include "html.h"
#include "inputs.h"
#include "page.h"
#include "pipeline_graph.h"
#include "plots.h"
#include "report.h"
#include "run_sections.h"

namespace fs = std::filesystem;

namespace homesight::report {

std::string RunData::type_of(const std::string& node) const {
  auto it = types.find(node);
  return it == types.end() ? std::string() : it->second;
}

const Json& RunData::node_results(const std::string& node) const {
  static const Json kNull;
  if (!results.contains("nodes") || !results["nodes"].is_object() || !results["nodes"].contains(node)) return kNull;
  return results["nodes"][node];
}

std::vector<std::string> result_nodes(const RunData& run) {
  std::vector<std::string> out;
  if (run.results.contains("nodes") && run.results["nodes"].is_object())
    for (const auto& [k, v] : run.results["nodes"].items()) out.push_back(k);
  return out;
}

std::string node_heading(const RunData& run, const std::string& node) {
  const std::string t = run.type_of(node);
  return escape(node) + (t.empty() ? "" : " <span class=\"caption\">(" + escape(t) + ")</span>");
}

std::string graph_section(const RunData& run) {
  if (run.graph.nodes.empty()) return "";
  PipelineGraph g = run.graph;
  for (auto& n : g.nodes)
    for (const auto& t : run.trainable)
      if (n.name == t) n.trainable = true;
  std::string out;
  if (!g.doc.empty()) out += "<p class=\"lead\">" + escape(g.doc) + "</p>\n";
  out +=
      "<p class=\"caption\">Top to bottom by dependency; output ports under a box, input ports above it; "
      "a double border marks a trained node.</p>\n";
  out += graph_svg(g, "pipeline-graph");
  out += "<details><summary>config.resolved.yaml</summary><pre>" + escape(run.config_text) + "</pre></details>\n";
  return out;
}

std::string timings_section(const RunData& run) {
  if (!run.profile.is_array() || run.profile.empty()) return "";
  std::vector<Bar> bars;
  Table t({"node", "type", "calls", "cache hits", "total ms", "mean ms", "p95 ms", "fit ms"});
  t.numeric_from(2);
  for (const auto& p : run.profile) {
    if (!p.is_object()) continue;
    const std::string node = p.value("node", std::string("?"));
    auto num = [&](const char* k) { return p.contains(k) && p[k].is_number() ? p[k].get<double>() : 0.0; };
    auto cell = [&](const char* k) { return p.contains(k) ? format_value(p[k]) : std::string(); };
    const bool source = p.value("source", false);
    t.row({escape(node) + (source ? " <span class=\"caption\">(source)</span>" : ""),
           escape(p.value("type", std::string())), cell("calls"), cell("cache_hits"), cell("total_ms"), cell("mean_ms"),
           cell("p95_ms"), cell("fit_ms")});
    if (source && num("calls") == 0) continue;
    std::string note = format_number(num("calls")) + " calls, mean " + format_number(num("mean_ms")) + " ms";
    if (num("cache_hits") > 0) note += ", " + format_number(num("cache_hits")) + " cache hits";
    bars.push_back({node, num("total_ms"), note});
  }
  return "<p class=\"lead\">Total time per node over the run (profile.json).</p>\n" +
         bar_chart_svg(bars, "ms", "timings", "total milliseconds per node") + t.html();
}

std::string failures_section(const RunData& run) {
  std::string out;
  if (run.errors.is_array()) {
    if (run.errors.empty()) {
      out += "<p class=\"ok\">No sample failed.</p>\n";
    } else {
      Table t({"sample", "index", "node", "phase", "category", "message"});
      for (const auto& e : run.errors) {
        if (!e.is_object()) continue;
        auto cell = [&](const char* k) { return e.contains(k) ? format_value(e[k]) : std::string(); };
        t.row({cell("sample"), cell("index"), cell("node"), cell("phase"), cell("category"),
               "<code>" + cell("message") + "</code>"});
      }
      out += "<p class=\"bad\">" + std::to_string(run.errors.size()) + " failed sample" +
             (run.errors.size() == 1 ? "" : "s") + " (errors.json); the run skipped them.</p>\n" + t.html();
    }
  }
  // warnings the nodes reported in their results
  Table w({"node", "warning", "samples", "first sample"});
  for (const auto& n : result_nodes(run)) {
    const Json& r = run.node_results(n);
    if (!r.is_object() || !r.contains("warnings") || !r["warnings"].is_array()) continue;
    for (const auto& x : r["warnings"]) {
      if (x.is_string()) {
        w.row({escape(n), escape(x.get<std::string>()), "", ""});
      } else if (x.is_object()) {
        w.row({escape(n), format_value(x.value("message", Json())), format_value(x.value("samples", Json())),
               format_value(x.value("first_sample", Json()))});
      }
    }
  }
  if (!w.empty()) out += "<h3>Warnings</h3>\n" + w.html();
  return out;
}

namespace {

// An optional JSON file: null when absent; a warning (and null) when it cannot be parsed.
Json optional_json(const std::string& path, std::vector<std::string>& warnings) {
  if (!file_exists(path)) return nullptr;
  try {
    return read_json(path);
  } catch (const Error& e) {
    warnings.push_back(e.describe());
    return nullptr;
  }
}

std::string overview(const RunData& run) {
  const Json& r = run.results;
  Table t({"", ""}, "kv");
  t.row({"run directory", "<code>" + escape(run.dir) + "</code>"});
  for (const char* k : {"pipeline", "samples", "failed", "interrupted"})
    if (r.contains(k)) t.row({k, format_value(r[k])});
  std::string out = t.html();
  if (run.plugins.is_array() && !run.plugins.empty()) {
    Table p({"plugin", "version", "ABI", "build", "loaded"});
    for (const auto& x : run.plugins) {
      if (!x.is_object()) continue;
      p.row({format_value(x.value("name", Json())), format_value(x.value("version", Json())),
             format_value(x.value("abi_version", Json())), format_value(x.value("build_tag", Json())),
             format_value(x.value("loaded", Json()))});
    }
    out +=
        "<details><summary>plugins (" + std::to_string(run.plugins.size()) + ")</summary>" + p.html() + "</details>\n";
  }
  return out;
}

}  // namespace

std::string run_report(const std::string& run_dir, std::vector<std::string>& warnings) {
  RunData run;
  run.dir = run_dir;
  run.results = read_json(run_dir + "/results.json");
  if (!run.results.is_object())
    throw data_error("not a homesight results file (expected a JSON object)")
        .at(SourceLocation{run_dir + "/results.json", 0, 0});
  if (run.results.contains("nodes") && !run.results["nodes"].is_object())
    throw data_error("'nodes' is not an object").at(SourceLocation{run_dir + "/results.json", 0, 0});
  run.profile = optional_json(run_dir + "/profile.json", warnings);
  run.errors = optional_json(run_dir + "/errors.json", warnings);
  run.plugins = optional_json(run_dir + "/plugins.json", warnings);
  read_bytes(run_dir + "/config.resolved.yaml", run.config_text);
  if (run.profile.is_array())
    for (const auto& p : run.profile)
      if (p.is_object() && p.contains("node") && p["node"].is_string()) {
        if (p.contains("type") && p["type"].is_string()) run.types[p["node"]] = p["type"].get<std::string>();
        if (p.contains("state")) run.trainable.push_back(p["node"].get<std::string>());
      }
  if (!run.config_text.empty()) {
    try {
      run.graph = read_pipeline_graph(run.config_text, run_dir + "/config.resolved.yaml");
    } catch (const Error& e) {
      warnings.push_back(e.describe() + " (no pipeline graph)");
    }
    for (const auto& n : run.graph.nodes)
      if (!n.type.empty() && !run.types.count(n.name) && n.name != "source") run.types[n.name] = n.type;
  }

  const std::string name = run.results.contains("pipeline") && run.results["pipeline"].is_string()
                               ? run.results["pipeline"].get<std::string>()
                               : fs::path(run_dir).filename().string();
  Page page("homesight run: " + name);
  page.section("overview", "Run", overview(run));
  auto add = [&](const char* id, const char* heading, const std::string& body) {
    if (!body.empty()) page.section(id, heading, body);
  };
  add("pipeline", "Pipeline", graph_section(run));
  add("recognition", "Recognition", recognition_section(run));
  add("segmentation", "Segmentation", segmentation_section(run));
  add("semantic-map", "Semantic map", semantic_map_section(run));
  add("pictures", "Pictures", pictures_section(run));
  add("tables", "Tables", artifact_tables_section(run));
  add("measures", "All measures", measures_section(run));
  add("timings", "Timings", timings_section(run));
  add("failures", "Failed samples", failures_section(run));
  for (const auto& w : warnings) page.notice(w);
  return page.html();
}

}  // namespace homesight::report
