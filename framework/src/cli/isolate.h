#pragma once
// `homesight run --isolate` (docs/reliability.md): the pipeline runs in a worker process this one
// forks and watches. A sample that crashes the worker (a segfault in a plugin) or runs longer
// than --sample-timeout costs that sample: the supervisor records it, and a new worker re-runs
// the pipeline with the sample skipped, getting everything already computed back from the cache.
#include <functional>

#include "executor/isolation.h"

namespace homesight::cli {

struct SuperviseOptions {
  double sample_timeout_s = 0;     // 0: no limit
  std::size_t max_restarts = 100;  // a run whose workers keep dying this often gives up
};

// Runs `worker` (which returns an exit code) in forked children until one exits; returns its exit
// code. Throws Error when a worker dies outside any sample or too often.
int supervise(const SuperviseOptions& options, const std::function<int(const Isolation&)>& worker);

}  // namespace homesight::cli
