#pragma once
#include <atomic>
#include <string>
#include <vector>

#include "homesight/runtime/graph.h"
#include "homesight/runtime/plugin_loader.h"

namespace homesight {

struct Isolation;  // framework/src/executor/isolation.h

struct RunOptions {
  std::string out_dir;    // run directory; created
  int threads = 1;        // samples in parallel
  std::string cache_dir = ".homesight-cache";
  bool use_cache = true;
  std::vector<std::string> taps;  // "node.port"
  int on_error = -1;      // -1: the pipeline's setting; else OnError
  bool progress = false;  // draw a progress bar on stderr
  // > 0: instead of the bar, a progress line every so many seconds (logs, batch jobs).
  double progress_log_seconds = 0;
  std::string progress_context;  // heads every progress line, e.g. a sweep's "batch 1/2"
  bool timing_table = true;  // print the per-node timing table to stderr after the run
  std::vector<PluginRecord> plugins;  // written to plugins.json
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop taking new samples
  // Set in a worker of `run --isolate`: samples its supervisor took out, and the board where the
  // worker's threads say what they run.
  const Isolation* isolation = nullptr;
};

struct NodeProfile {
  std::string node;
  std::size_t calls = 0, cache_hits = 0;
  double total_ms = 0, mean_ms = 0, p95_ms = 0;
};

struct RunSummary {
  std::size_t samples = 0;     // samples the run phase streamed
  std::size_t failed = 0;      // samples that failed (skipped)
  bool interrupted = false;
  std::string out_dir;
  std::vector<NodeProfile> profile;  // in graph order; sources first
  Json results = Json::object();
  int exit_code() const { return failed ? 3 : (interrupted ? 1 : 0); }
};

// Fit every trainable node (from the cache when its state is there), then run. Writes the run
// directory. Throws Error for problems that stop the whole run (abort policy, bad taps, ...).
RunSummary run(const Graph& graph, const Registry& registry, const RunOptions& options);

}  // namespace homesight
