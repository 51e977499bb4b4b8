#pragma once
// Shared by the test_executor_*.cpp files: build a pipeline from YAML text with the test
// plugin, run it into a temp dir, and read back what the run wrote.
#include <string>

#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "test_support.h"

namespace homesight::test {

inline Graph pipeline(const std::string& yaml, const LoadOptions& load = {}, const Registry* registry = nullptr) {
  return load_graph_text(yaml, "test.yaml", registry ? *registry : test_registry(), load);
}

// Quiet options writing into `out` and caching into `cache`.
inline RunOptions quiet_options(const std::string& out, const std::string& cache, int threads = 1) {
  RunOptions o;
  o.out_dir = out;
  o.cache_dir = cache;
  o.threads = threads;
  o.timing_table = false;
  o.progress = false;
  return o;
}

inline Json read_json(const std::string& path) { return Json::parse(read_file(path)); }

// CLI arguments with the test plugin's directory on the plugin path (for run_cli).
inline std::vector<std::string> with_test_plugins(std::vector<std::string> args) {
  args.insert(args.begin(), {"--plugin-path", test_plugin_dir()});
  return args;
}

// The profile.json row of `node` (null when absent).
inline Json profile_row(const std::string& run_dir, const std::string& node) {
  for (const auto& row : read_json(run_dir + "/profile.json"))
    if (row["node"] == node) return row;
  return nullptr;
}
inline long long calls(const std::string& run_dir, const std::string& node) {
  Json row = profile_row(run_dir, node);
  return row.is_null() ? -1 : row["calls"].get<long long>();
}
inline long long cache_hits(const std::string& run_dir, const std::string& node) {
  Json row = profile_row(run_dir, node);
  return row.is_null() ? -1 : row["cache_hits"].get<long long>();
}

}  // namespace homesight::test
