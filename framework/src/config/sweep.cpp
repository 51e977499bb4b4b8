// Sweep expansion: --grid / --zip axes → points → one validated Graph per point; and the table
// a sweep's results make (the same for a whole sweep and for merged shards).
#include "homesight/runtime/sweep.h"

#include <cstdio>
#include <map>
#include <set>

#include "executor/hash.h"

namespace homesight {

namespace {

SourceLocation option_loc(const std::string& option) { return SourceLocation{option, 0, 0}; }

}  // namespace

std::vector<std::string> split_targets(const std::string& target) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto plus = target.find('+', start);
    out.push_back(target.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
    if (plus == std::string::npos) return out;
    start = plus + 1;
  }
}

namespace {

// Parses "NODE.PARAM=v1,v2" (or "A.X+B.Y=v1,v2": one axis setting several parameters to the same
// value) into an axis; diagnostics name the option.
bool parse_axis(const std::string& text, bool zip, SweepAxis& axis, std::vector<Diagnostic>& diags) {
  axis.option = std::string(zip ? "--zip " : "--grid ") + text;
  axis.zip = zip;
  const auto eq = text.find('=');
  bool ok = eq != std::string::npos;
  if (ok)
    for (const auto& part : split_targets(text.substr(0, eq))) {
      const auto dot = part.find('.');
      ok = ok && dot != std::string::npos && dot != 0 && dot + 1 != part.size();
    }
  if (!ok) {
    diags.push_back({option_loc(axis.option), std::string("expected ") + (zip ? "--zip" : "--grid") +
                                                  " NODE.PARAM=VALUE,VALUE,... (NODE is a node or a source)"});
    return false;
  }
  axis.target = text.substr(0, eq);
  axis.values = split_sweep_values(text.substr(eq + 1));
  if (axis.values.empty()) {
    diags.push_back({option_loc(axis.option), "'" + axis.target + "' has no values to sweep"});
    return false;
  }
  for (const auto& v : axis.values)
    if (v.empty()) {
      diags.push_back({option_loc(axis.option), "'" + axis.target + "' has an empty value (two commas in a row?)"});
      return false;
    }
  return true;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string number_text(const Json& v, bool short_form) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number_float()) {
    if (!short_form) return v.dump();
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
    return buf;
  }
  return "";
}

// Timings (`selection_ms`, `ms_per_frame`, `seconds`) differ from run to run; a table that must
// be the same however the sweep was split leaves them out unless --measure asks for them.
bool is_timing(const std::string& key) {
  auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return key.size() >= s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0;
  };
  return ends("_ms") || key == "ms" || key.rfind("ms_", 0) == 0 || ends("seconds") || ends("_s");
}

void collect_measures(const Json& j, const std::string& prefix, int depth, std::vector<std::string>& names,
                      std::set<std::string>& seen) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (is_timing(it.key())) continue;
    const std::string name = prefix + "." + it.key();
    const Json& v = it.value();
    if (v.is_number() || v.is_boolean() || v.is_null()) {  // null: a ratio undefined at this point
      if (seen.insert(name).second) names.push_back(name);
    } else if (v.is_object() && depth < 2) {
      collect_measures(v, name, depth + 1, names, seen);
    }
  }
}

// nodes.<a>.<b>.<c> of results → the value, or null.
const Json* lookup(const Json& results, const std::string& measure) {
  if (measure == "samples" || measure == "failed") return results.contains(measure) ? &results[measure] : nullptr;
  if (!results.contains("nodes")) return nullptr;
  const Json* cur = &results["nodes"];
  std::size_t start = 0;
  while (true) {
    const auto dot = measure.find('.', start);
    const std::string key = measure.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!cur->is_object() || !cur->contains(key)) {
      // A key may hold dots itself (a label, "object 3"): try the whole rest.
      const std::string rest = measure.substr(start);
      if (cur->is_object() && cur->contains(rest)) return &(*cur)[rest];
      return nullptr;
    }
    cur = &(*cur)[key];
    if (dot == std::string::npos) return cur;
    start = dot + 1;
  }
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::vector<std::string> split_sweep_values(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      cur += c;
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '\'' || c == '"')
      quote = c;
    else if (c == '[' || c == '{')
      ++depth;
    else if ((c == ']' || c == '}') && depth > 0)
      --depth;
    else if (c == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
      continue;
    }
    cur += c;
  }
  if (!cur.empty() || !out.empty()) out.push_back(trim(cur));
  return out;
}

std::vector<std::string> SweepPoint::sets() const {
  std::vector<std::string> out;
  for (const auto& [target, value] : assignments)
    for (const auto& part : split_targets(target)) out.push_back(part + "=" + value);
  return out;
}

Json SweepPoint::params_json() const {
  Json j = Json::object();
  for (const auto& [target, value] : assignments) {
    try {
      j[target] = yaml_to_json(value);
    } catch (...) {
      j[target] = value;
    }
  }
  return j;
}

std::vector<std::string> SweepSpec::targets() const {
  std::vector<std::string> out;
  for (const auto& a : axes) out.push_back(a.target);
  return out;
}

SweepSpec parse_sweep(const std::vector<std::string>& grid, const std::vector<std::string>& zip) {
  SweepSpec spec;
  std::vector<Diagnostic> diags;
  std::map<std::string, std::string> seen;  // target → option
  auto add = [&](const std::string& text, bool is_zip) {
    SweepAxis axis;
    if (!parse_axis(text, is_zip, axis, diags)) return;
    for (const auto& part : split_targets(axis.target)) {
      auto it = seen.find(part);
      if (it != seen.end()) {
        diags.push_back({option_loc(axis.option), "'" + part + "' is swept twice (also by " + it->second + ")"});
        return;
      }
      seen[part] = axis.option;
    }
    spec.axes.push_back(std::move(axis));
  };
  for (const auto& g : grid) add(g, false);
  for (const auto& z : zip) add(z, true);
  const SweepAxis* first_zip = nullptr;
  for (const auto& a : spec.axes) {
    if (!a.zip) continue;
    if (!first_zip)
      first_zip = &a;
    else if (a.values.size() != first_zip->values.size())
      diags.push_back({option_loc(a.option), "zipped axes advance together and need the same number of values: '" +
                                                 a.target + "' has " + std::to_string(a.values.size()) + ", '" +
                                                 first_zip->target + "' has " +
                                                 std::to_string(first_zip->values.size())});
  }
  if (!diags.empty()) throw ConfigErrors(std::move(diags));
  return spec;
}

std::vector<SweepPoint> expand_sweep(const SweepSpec& spec) {
  std::vector<const SweepAxis*> grid, zip;
  for (const auto& a : spec.axes) (a.zip ? zip : grid).push_back(&a);
  // Dimensions, slowest first: each grid axis, then the zip group as one dimension.
  std::vector<std::size_t> dims;
  for (const auto* a : grid) dims.push_back(a->values.size());
  if (!zip.empty()) dims.push_back(zip.front()->values.size());
  std::size_t total = 1;
  for (std::size_t d : dims) total *= d;

  std::vector<SweepPoint> points;
  points.reserve(total);
  for (std::size_t k = 0; k < total; ++k) {
    SweepPoint p;
    p.index = k;
    std::vector<std::size_t> digit(dims.size());
    std::size_t rest = k;
    for (std::size_t d = dims.size(); d-- > 0;) {
      digit[d] = rest % dims[d];
      rest /= dims[d];
    }
    for (std::size_t g = 0; g < grid.size(); ++g)
      p.assignments.emplace_back(grid[g]->target, grid[g]->values[digit[g]]);
    for (const auto* z : zip) p.assignments.emplace_back(z->target, z->values[digit.back()]);
    exec::Hasher h;
    h.add("sweep-point");
    for (const auto& [t, v] : p.assignments) h.add(t).add(v);
    char id[48];
    std::snprintf(id, sizeof id, "p%04zu-%08llx", k, static_cast<unsigned long long>(h.done().hi & 0xffffffffull));
    p.id = id;
    points.push_back(std::move(p));
  }
  return points;
}

std::vector<std::size_t> shard_points(std::size_t points, std::size_t shard, std::size_t count) {
  std::vector<std::size_t> out;
  if (count == 0 || shard >= count) return out;
  const std::size_t begin = shard * points / count, end = (shard + 1) * points / count;
  for (std::size_t k = begin; k < end; ++k) out.push_back(k);
  return out;
}

void parse_shard(const std::string& text, std::size_t& shard, std::size_t& count) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& s, std::size_t& out) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9) return false;
    out = std::stoul(s);
    return true;
  };
  if (slash == std::string::npos || !number(text.substr(0, slash), shard) || !number(text.substr(slash + 1), count))
    throw config_error("--shard expects I/N (shard I of N, 0 <= I < N), got '" + text + "'");
  if (count == 0) throw config_error("--shard " + text + ": N must be at least 1");
  if (shard >= count)
    throw config_error("--shard " + text + ": I counts from 0 and must be below N (" + std::to_string(count) +
                       "), got " + std::to_string(shard));
}

std::vector<Graph> load_sweep_graphs(const std::string& path, const Registry& registry, const LoadOptions& base,
                                     const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  std::vector<Graph> graphs;
  std::vector<Diagnostic> all;
  std::set<std::string> seen;
  auto keep = [&](Diagnostic d) {
    const std::string k = d.str();
    if (seen.insert(k).second) all.push_back(std::move(d));
  };
  for (const SweepPoint& p : points) {
    LoadOptions opt = base;
    const std::vector<std::string> sets = p.sets();
    opt.sets.insert(opt.sets.end(), sets.begin(), sets.end());
    try {
      graphs.push_back(load_graph(path, registry, opt));
    } catch (const ConfigErrors& e) {
      for (Diagnostic d : e.diagnostics()) {
        // An error at a point's own --set is the axis's: show the --grid/--zip option.
        std::size_t k = 0;
        for (const auto& assignment : p.assignments)
          for (std::size_t n = split_targets(assignment.first).size(); n-- > 0; ++k)
            if (d.location.file == "--set " + sets[k]) {
              for (const auto& axis : spec.axes)
                if (axis.target == assignment.first) d.location = option_loc(axis.option);
            }
        keep(std::move(d));
      }
    }
  }
  if (!all.empty()) throw ConfigErrors(std::move(all));
  return graphs;
}

SweepTable sweep_table(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::vector<Json>& results,
                       const std::vector<std::string>& statuses, const std::vector<std::string>& measures) {
  // Every measure of the results, in first-appearance order over the points.
  std::vector<std::string> found{"samples", "failed"};
  std::set<std::string> seen(found.begin(), found.end());
  for (const Json& r : results)
    if (r.is_object() && r.contains("nodes") && r["nodes"].is_object())
      for (auto it = r["nodes"].begin(); it != r["nodes"].end(); ++it)
        collect_measures(it.value(), it.key(), 1, found, seen);
  std::vector<std::string> names;
  if (measures.empty()) names = found;
  for (const auto& m : measures) {
    if (m.find('.') != std::string::npos || m == "samples" || m == "failed") {
      names.push_back(m);
      continue;
    }
    for (const auto& f : found)  // a node name: all of that node's measures
      if (f.rfind(m + ".", 0) == 0) names.push_back(f);
  }
  SweepTable t;
  t.columns.push_back("point");
  for (const auto& target : spec.targets()) t.columns.push_back(target);
  t.columns.push_back("status");
  for (const auto& n : names) t.columns.push_back(n);
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::vector<std::string> row;
    row.push_back(std::to_string(points[k].index));
    for (const auto& [target, value] : points[k].assignments) row.push_back(value);
    row.push_back(k < statuses.size() ? statuses[k] : "missing");
    for (const auto& n : names) {
      const Json* v = k < results.size() && results[k].is_object() ? lookup(results[k], n) : nullptr;
      row.push_back(v ? number_text(*v, false) : "");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string table_csv(const SweepTable& t) {
  std::string out;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + csv_cell(cells[i]);
    out += "\n";
  };
  line(t.columns);
  for (const auto& r : t.rows) line(r);
  return out;
}

std::string table_markdown(const SweepTable& t) {
  auto cell = [](std::string s) {
    // Numbers to 4 significant digits; '|' escaped.
    if (!s.empty() && s.find_first_not_of("0123456789.-+eE") == std::string::npos && s.find('.') != std::string::npos) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.4g", std::stod(s));
      s = buf;
    }
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::string out = "|";
  for (const auto& c : t.columns) out += " " + cell(c) + " |";
  out += "\n|";
  for (std::size_t i = 0; i < t.columns.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : t.rows) {
    out += "|";
    for (const auto& c : r) out += " " + cell(c) + " |";
    out += "\n";
  }
  return out;
}

Json sweep_manifest(const std::string& pipeline, const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  Json axes = Json::array();
  for (const auto& a : spec.axes) axes.push_back({{"target", a.target}, {"values", a.values}, {"zip", a.zip}});
  Json pts = Json::array();
  for (const auto& p : points) {
    Json assignments = Json::array();
    for (const auto& [target, value] : p.assignments) assignments.push_back(Json::array({target, value}));
    pts.push_back({{"index", p.index}, {"id", p.id}, {"assignments", assignments}, {"params", p.params_json()}});
  }
  return Json{{"format", "homesight-sweep"}, {"version", 1}, {"pipeline", pipeline}, {"axes", axes}, {"points", pts}};
}

}  // namespace homesight
