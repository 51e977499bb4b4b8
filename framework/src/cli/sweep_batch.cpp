#include "sweep_batch.h"

#include <cstdio>
#include <filesystem>
#include <set>

#include "config/emit.h"
#include "executor/files.h"
#include "executor/hash.h"
#include "sweep_dir.h"

namespace fs = std::filesystem;

namespace homesight::cli {

namespace {

// Object keys sorted at every level, so two points' parameters compare equal however written.
std::string canonical(const Json& j) { return nlohmann::json::parse(j.dump()).dump(); }

// What must be equal for two points to share one run: the sources they stream and the settings.
// The pipeline's name is not part of it: points of several sweeps (`sweep A --and B`) whose
// sources are equal share their frames too. For shared fits only the fit source matters.
std::string batch_key(const Graph& g, BatchBy by) {
  Json k = Json::array();
  for (const auto& s : g.sources)
    if (by == BatchBy::Sources || s.name == g.settings.fit_source)
      k.push_back(Json::array({s.name, s.type, canonical(s.params)}));
  k.push_back(Json::array({int(g.settings.on_error), g.settings.threads, g.settings.fit_source}));
  if (by == BatchBy::Sources) k.push_back(g.settings.run_source);
  return k.dump();
}

// A node's identity in the merged graph: its type, parameters, cache and fit_every settings and where each
// input comes from (already in merged names). Equal identities compute equal values.
std::string node_key(const NodeConfig& n, const std::map<std::string, std::string>& names) {
  Json in = Json::array();
  for (const auto& b : n.inputs) {
    Json from = Json::array();
    for (const auto& r : b.from)
      from.push_back(Json::array({r.node == kSourceRef ? r.node : names.at(r.node), r.port}));
    in.push_back(Json::array({b.port, from}));
  }
  return Json::array({n.type, canonical(n.params), n.cache, n.fit_every, in}).dump();
}

Json read_rows(const std::string& path) {
  Json j = read_json_file(path);
  return j.is_array() ? j : Json::array();
}

// Hard links where the file system allows them (the batch's copy stays), else copies.
void link_tree(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (!fs::exists(from, ec)) return;
  if (fs::is_regular_file(from, ec)) {
    fs::create_directories(to.parent_path(), ec);
    fs::remove(to, ec);
    fs::create_hard_link(from, to, ec);
    if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    return;
  }
  for (const auto& e : fs::recursive_directory_iterator(from, ec)) {
    if (!e.is_regular_file()) continue;
    link_tree(e.path(), to / fs::relative(e.path(), from));
  }
}

}  // namespace

std::vector<SweepBatch> make_batches(const std::vector<Graph>& graphs, const std::vector<SweepPoint>& points,
                                     const std::vector<std::size_t>& pending, BatchBy by) {
  std::vector<SweepBatch> batches;
  std::map<std::string, std::size_t> batch_of;              // batch key -> index
  std::vector<std::map<std::string, std::size_t>> node_of;  // per batch: node key -> merged index
  for (std::size_t p : pending) {
    const Graph& g = graphs[p];
    const std::string key = batch_key(g, by);
    auto it = batch_of.find(key);
    if (it == batch_of.end()) {
      it = batch_of.emplace(key, batches.size()).first;
      SweepBatch b;
      b.graph.name = g.name;
      b.graph.file = g.file;
      b.graph.doc = g.doc;
      b.graph.vars = g.vars;
      b.graph.sources = g.sources;
      b.graph.settings = g.settings;
      for (const auto& s : g.sources) b.owner[s.name] = 0;
      batches.push_back(std::move(b));
      node_of.emplace_back();
    }
    SweepBatch& b = batches[it->second];
    auto& index = node_of[it->second];
    const std::size_t k = b.points.size();
    b.points.push_back(p);
    std::map<std::string, std::string> names;
    std::set<std::size_t> claimed;  // merged nodes this point uses: two alike nodes of one point stay two
    for (const auto& s : g.sources) names[s.name] = s.name;
    for (const auto& n : g.nodes) {
      const std::string nk = node_key(n, names);
      auto found = index.find(nk);
      if (found != index.end() && claimed.insert(found->second).second) {
        names[n.name] = b.graph.nodes[found->second].name;
        continue;
      }
      // A node of its own: its name, or, when an earlier point's variant has it, name__p<index>.
      std::string merged = n.name;
      for (int extra = 0; b.owner.count(merged); ++extra)
        merged = n.name + "__p" + std::to_string(points[p].index) + (extra ? "_" + std::to_string(extra) : "");
      claimed.insert(b.graph.nodes.size());
      NodeConfig copy = n;
      copy.name = merged;
      for (auto& binding : copy.inputs)
        for (auto& r : binding.from)
          if (r.node != kSourceRef) r.node = names.at(r.node);
      index.emplace(nk, b.graph.nodes.size());  // keeps the first when nk is there already
      b.graph.nodes.push_back(std::move(copy));
      b.owner[merged] = k;
      names[n.name] = merged;
    }
    b.names.push_back(std::move(names));
  }
  for (auto& b : batches) {
    exec::Hasher h;
    h.add(by == BatchBy::Sources ? "sweep-batch" : "sweep-fits");
    for (std::size_t p : b.points) h.add(points[p].id);
    char id[48];
    std::snprintf(id, sizeof id, "%s%04zu-%08llx", by == BatchBy::Sources ? "b" : "f", points[b.points.front()].index,
                  static_cast<unsigned long long>(h.done().hi & 0xffffffffull));
    b.id = id;
    b.graph.resolved_yaml = "# The merged graph of sweep points";
    for (std::size_t p : b.points) b.graph.resolved_yaml += " " + std::to_string(points[p].index);
    b.graph.resolved_yaml += ": each node that points configure alike appears once.\n" + config::emit_resolved(b.graph);
  }
  return batches;
}

void write_batch_point(const SweepBatch& batch, std::size_t k, const Graph& point_graph,
                       const std::vector<SweepPoint>& points, const std::string& batch_dir, const RunSummary& summary,
                       const std::string& point_dir, Json& record) {
  const auto& names = batch.names[k];
  std::map<std::string, std::string> own;  // merged name -> this point's name
  for (const auto& [mine, merged] : names) own[merged] = mine;
  auto owner_id = [&](const std::string& merged) { return points[batch.points[batch.owner.at(merged)]].id; };
  auto owned = [&](const std::string& merged) { return batch.owner.at(merged) == k; };

  std::error_code ec;
  fs::create_directories(point_dir + "/state", ec);
  fs::create_directories(point_dir + "/artifacts", ec);
  if (ec) throw internal_error("cannot create the run directory '" + point_dir + "': " + ec.message());
  exec::write_file_atomic(point_dir + "/config.resolved.yaml", point_graph.resolved_yaml);
  link_tree(batch_dir + "/plugins.json", point_dir + "/plugins.json");

  // The point's units in the order its own run would list them: used sources, then its nodes.
  std::vector<std::string> units;
  for (const auto& row : read_rows(batch_dir + "/profile.json"))
    if (row.value("source", false)) units.push_back(row["node"].get<std::string>());
  for (const auto& n : point_graph.nodes) units.push_back(names.at(n.name));

  // Errors at this point's nodes; a sample that failed at one of them failed in this point.
  Json errors = Json::array();
  std::set<std::pair<std::string, std::size_t>> failed;
  for (Json e : read_rows(batch_dir + "/errors.json")) {
    const std::string node = e.value("node", std::string());
    if (!node.empty() && !own.count(node)) continue;
    if (!node.empty()) e["node"] = own[node];
    failed.insert({e.value("phase", std::string()), e.value("index", std::size_t(0))});
    errors.push_back(std::move(e));
  }

  const Json& all = summary.results.contains("nodes") ? summary.results["nodes"] : Json::object();
  Json reports = Json::object();
  for (const auto& merged : units)
    if (all.contains(merged)) reports[own[merged]] = all[merged];
  Json results = summary.results;
  results["pipeline"] = point_graph.name;
  results["failed"] = failed.size();
  results["nodes"] = std::move(reports);
  results["batch"] = {{"id", batch.id}, {"points", batch.points.size()}};

  // Each node's calls are counted in the first point that uses it; the others say where it ran.
  std::map<std::string, Json> rows;
  for (const auto& row : read_rows(batch_dir + "/profile.json")) rows[row["node"].get<std::string>()] = row;
  Json profile = Json::array(), calls = Json::object();
  for (const auto& merged : units) {
    if (!rows.count(merged)) continue;
    Json row = rows[merged];
    row["node"] = own[merged];
    if (!owned(merged)) {
      for (const char* f : {"calls", "cache_hits"}) row[f] = 0;
      for (const char* f : {"total_ms", "mean_ms", "p95_ms"}) row[f] = 0.0;
      if (row.contains("fit_ms")) row["fit_ms"] = 0.0;
      row["computed_in"] = owner_id(merged);
    }
    calls[own[merged]] = {{"calls", row["calls"]}, {"cache_hits", row["cache_hits"]}};
    profile.push_back(std::move(row));
    link_tree(batch_dir + "/state/" + merged + ".bin", point_dir + "/state/" + own[merged] + ".bin");
    link_tree(batch_dir + "/artifacts/" + merged, point_dir + "/artifacts/" + own[merged]);
  }
  exec::write_file_atomic(point_dir + "/profile.json", profile.dump(2) + "\n");
  exec::write_file_atomic(point_dir + "/errors.json", errors.dump(2) + "\n");
  // results.json last: a run directory that has it is complete.
  exec::write_file_atomic(point_dir + "/results.json",
                          results.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");

  record["status"] = failed.empty() ? "ok" : "failed_samples";
  record["samples"] = summary.samples;
  record["failed"] = failed.size();
  record["nodes"] = std::move(calls);
  record["batch"] = batch.id;
}

}  // namespace homesight::cli
