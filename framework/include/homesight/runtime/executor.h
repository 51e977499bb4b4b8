#pragma once
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "homesight/runtime/graph.h"
#include "homesight/runtime/plugin_loader.h"

namespace homesight {

struct Isolation;  // framework/src/executor/isolation.h

struct RunOptions {
  std::string out_dir;  // run directory; created
  int threads = 1;      // samples in parallel
  std::string cache_dir = ".homesight-cache";
  bool use_cache = true;
  std::vector<std::string> taps;  // "node.port"
  int on_error = -1;              // -1: the pipeline's setting; else OnError
  bool progress = false;          // draw a progress bar on stderr
  // > 0: instead of the bar, a progress line every so many seconds (logs, batch jobs).
  double progress_log_seconds = 0;
  std::string progress_context;             // heads every progress line, e.g. a sweep's "batch 1/2"
  bool timing_table = true;                 // print the per-node timing table to stderr after the run
  std::vector<PluginRecord> plugins;        // written to plugins.json
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop taking new samples
  // Set in a worker of `run --isolate`: samples its supervisor took out, and the board where the
  // worker's threads say what they run.
  const Isolation* isolation = nullptr;
  // Each trainable node's state from DIR/<node>.bin (a run directory's state/, or the run
  // directory itself) instead of the cache or a fit: the fit source is not read at all.
  std::string state_dir;
  // Fit every trainable node (from the cache when its state is there, storing it there when
  // fitted), then stop: no run phase. A sweep's shared fits use it to fit, in one pass over the
  // training set, the classifiers of points whose test sets differ (docs/sweeps.md).
  bool fit_only = false;
  // A live run (homesight ros): the run source's samples arrive while the run goes on.
  // live_next(i, s) blocks until sample i has arrived, fills `s` and returns true, or returns
  // false when no more will come (shutdown); the run source's enumerate() is not called and the
  // run phase neither reads nor writes the cache (a live frame is never seen twice).
  std::function<bool(std::size_t index, SampleInfo& sample)> live_next;
  // Outputs to hand to on_sample after each run sample, in sample order: "node.port" as for
  // taps (`source.frame` is the run source's). values[k] is empty when observe[k] gave nothing
  // (the node failed or was not reached). on_sample runs on a worker thread, one call at a time.
  std::vector<std::string> observe;
  std::function<void(const SampleInfo& sample, const std::vector<Value>& values, bool failed)> on_sample;
};

struct NodeProfile {
  std::string node;
  std::size_t calls = 0, cache_hits = 0;
  double total_ms = 0, mean_ms = 0, p95_ms = 0;
};

struct RunSummary {
  std::size_t samples = 0;  // samples the run phase streamed
  std::size_t failed = 0;   // samples that failed (skipped)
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
