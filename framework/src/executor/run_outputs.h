#pragma once
// What a run leaves behind: the per-node profile, errors.json, plugins.json, and the timing
// table printed to stderr.
#include <string>
#include <vector>

#include "executor/pass.h"

namespace homesight::exec {

// Merges every worker's figures for `inst`.
NodeProfile merge_profile(const Instance& inst, const std::vector<std::vector<UnitStats>>& workers);

Json profile_json(const std::vector<NodeProfile>& profile, const std::vector<const Instance*>& instances);
Json errors_json(const std::vector<SampleError>& errors);
Json plugins_json(const std::vector<PluginRecord>& plugins);
// results.json `timing`: wall time of the fit and run phases, run throughput, and the per-sample
// node time of the run (every node's process() for that sample, the source not counted).
Json timing_json(double fit_wall_ms, double run_wall_ms, std::vector<double> sample_ms, std::size_t threads);

// Pretty-printed, atomically.
void write_json_file(const std::string& path, const Json& j);

void print_timing_table(const std::vector<NodeProfile>& profile);

}  // namespace homesight::exec
