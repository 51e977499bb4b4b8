#pragma once
// What the workers of one pass share, and what one sample's evaluation hands back.
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "executor/cache_store.h"
#include "executor/isolation.h"
#include "executor/order_gate.h"
#include "executor/plan.h"

namespace homesight::exec {

struct SampleError {
  std::string phase;  // "run" or "fit <node>"
  std::string sample;
  std::size_t index = 0;
  std::string node;
  ErrorCategory category = ErrorCategory::Internal;
  std::string message;
};

// A tapped output port of the run.
struct TapPlan {
  std::string name;  // "node.port"
  std::size_t unit = 0, port = 0;
  const TypeOps* ops = nullptr;
  std::string type;
};

struct SampleResult {
  std::size_t index = 0;
  bool ran = false;  // false: skipped because the run is aborting
  std::vector<SampleError> errors;
  std::vector<std::string> tap_lines;  // per tap: this sample's JSON lines
  std::vector<Value> observed;         // per RunOptions::observe entry (empty: not produced)
  // Run passes: the report share (ProcessContext::report) of each unit the sample reached, ran
  // or replayed from the cache, by unit index.
  std::vector<std::pair<std::size_t, Json>> report_shares;
  double node_ms = 0;  // time in the nodes' process() for this sample (the source not counted)
  // Fit passes, per plan.fit_targets entry: whether the sample reached that target, and its inputs.
  std::vector<char> has_training;
  std::vector<TrainingSample> training;
};

struct PassShared {
  PassShared(const PhasePlan& p, const CacheStore* c, OnError policy, const std::vector<TapPlan>* t)
      : plan(p), cache(c), on_error(policy), taps(t) {
    for (std::size_t i = 0; i < plan.gates; ++i) gates.push_back(std::make_unique<OrderGate>());
  }

  // Under the abort policy: keep the error of the earliest sample, and stop taking samples.
  void abort_with(std::size_t index, const Error& e) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!first_error || index < first_error_index) {
      first_error = e;
      first_error_index = index;
    }
    abort.store(true);
  }

  const PhasePlan& plan;
  const CacheStore* cache;  // null: caching is off
  OnError on_error;
  const std::vector<TapPlan>* taps;               // null: no taps in this pass
  const std::vector<TapPlan>* observe = nullptr;  // outputs copied into SampleResult::observed
  // A supervised worker's board and the samples its supervisor took out (null: not supervised).
  const Isolation* isolation = nullptr;
  PassKind pass = PassKind::Run;
  std::vector<std::unique_ptr<OrderGate>> gates;
  std::atomic<bool> abort{false};
  std::mutex mutex;
  std::optional<Error> first_error;
  std::size_t first_error_index = 0;
};

}  // namespace homesight::exec
