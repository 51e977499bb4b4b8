#include "executor/run_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "executor/files.h"

namespace homesight::exec {

NodeProfile merge_profile(const Instance& inst, const std::vector<std::vector<UnitStats>>& workers) {
  NodeProfile p;
  p.node = inst.name;
  std::vector<float> durations;
  for (const auto& w : workers) {
    const UnitStats& s = w[inst.id];
    p.calls += s.calls;
    p.cache_hits += s.cache_hits;
    durations.insert(durations.end(), s.durations_ms.begin(), s.durations_ms.end());
  }
  for (float d : durations) p.total_ms += d;
  if (!durations.empty()) {
    p.mean_ms = p.total_ms / durations.size();
    // Nearest-rank 95th percentile.
    const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * durations.size()));
    const std::size_t k = rank ? rank - 1 : 0;
    std::nth_element(durations.begin(), durations.begin() + k, durations.end());
    p.p95_ms = durations[k];
  }
  return p;
}

Json profile_json(const std::vector<NodeProfile>& profile, const std::vector<const Instance*>& instances) {
  Json out = Json::array();
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const NodeProfile& p = profile[i];
    const Instance& inst = *instances[i];
    Json row = {{"node", p.node},         {"type", inst.type},    {"calls", p.calls},  {"cache_hits", p.cache_hits},
                {"total_ms", p.total_ms}, {"mean_ms", p.mean_ms}, {"p95_ms", p.p95_ms}};
    if (inst.is_source) row["source"] = true;
    if (inst.contract->is_trainable() && inst.trained) {
      row["state"] = inst.state_origin;  // "fit", "cache" or "state_dir" (--state DIR)
      row["fit_ms"] = inst.fit_ms;
    }
    out.push_back(std::move(row));
  }
  return out;
}

Json errors_json(const std::vector<SampleError>& errors) {
  Json out = Json::array();
  for (const auto& e : errors)
    out.push_back({{"sample", e.sample},
                   {"index", e.index},
                   {"node", e.node},
                   {"phase", e.phase},
                   {"category", to_string(e.category)},
                   {"message", e.message}});
  return out;
}

Json timing_json(double fit_wall_ms, double run_wall_ms, std::vector<double> sample_ms, std::size_t threads) {
  Json t = {{"threads", threads}, {"fit_ms", fit_wall_ms}, {"run_ms", run_wall_ms}};
  t["samples_per_s"] = run_wall_ms > 0 ? Json(1000.0 * double(sample_ms.size()) / run_wall_ms) : Json(nullptr);
  Json per = {{"mean", nullptr}, {"median", nullptr}, {"p95", nullptr}};
  if (!sample_ms.empty()) {
    std::sort(sample_ms.begin(), sample_ms.end());
    double sum = 0;
    for (double v : sample_ms) sum += v;
    const std::size_t n = sample_ms.size();
    per["mean"] = sum / double(n);
    per["median"] = n % 2 ? sample_ms[n / 2] : 0.5 * (sample_ms[n / 2 - 1] + sample_ms[n / 2]);
    const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * double(n)));  // nearest rank, as above
    per["p95"] = sample_ms[rank ? rank - 1 : 0];
  }
  t["sample_ms"] = std::move(per);
  return t;
}

Json plugins_json(const std::vector<PluginRecord>& plugins) {
  Json out = Json::array();
  for (const auto& p : plugins) {
    Json row = {{"name", p.name},           {"version", p.version},         {"file", p.file},
                {"build_tag", p.build_tag}, {"abi_version", p.abi_version}, {"loaded", p.loaded}};
    if (p.conflict) row["conflict"] = true;
    if (!p.reason.empty()) row["reason"] = p.reason;
    out.push_back(std::move(row));
  }
  return out;
}

// Text that is not UTF-8 (a file name from a foreign file system in a sample id or an error) is
// written with U+FFFD in its place: throwing here would lose a finished run's results.
void write_json_file(const std::string& path, const Json& j) {
  write_file_atomic(path, j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
}

void print_timing_table(const std::vector<NodeProfile>& profile) {
  std::size_t width = 4;
  for (const auto& p : profile) width = std::max(width, p.node.size());
  const int w = static_cast<int>(width);
  std::fprintf(stderr, "%-*s %10s %10s %12s %10s %10s\n", w, "node", "calls", "cache hits", "total ms", "mean ms",
               "p95 ms");
  for (const auto& p : profile)
    std::fprintf(stderr, "%-*s %10zu %10zu %12.1f %10.3f %10.3f\n", w, p.node.c_str(), p.calls, p.cache_hits,
                 p.total_ms, p.mean_ms, p.p95_ms);
}

}  // namespace homesight::exec
