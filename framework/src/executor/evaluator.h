#pragma once
// Evaluates one sample of a pass, demand-driven: a root asks for its inputs, a cacheable node
// whose outputs are in the cache answers from it without running (nor running its upstream),
// everything else runs once per sample. One evaluator per worker thread; it reuses its buffers.
#include <cstdint>
#include <vector>

#include "executor/pass.h"

namespace homesight::exec {

class SampleEvaluator {
 public:
  // `stats` is this worker's, indexed by Instance::id.
  SampleEvaluator(PassShared& shared, std::vector<UnitStats>& stats, std::size_t worker);

  void evaluate(const SampleInfo& sample, SampleResult& result);

 private:
  enum Status : std::uint8_t { Pending, Ok, Failed };

  bool demand(std::size_t unit);
  bool gather_inputs(std::size_t unit, PortValues& in);
  bool run_unit(std::size_t unit);
  void fail(std::size_t unit, Error e);
  void check_outputs(std::size_t unit) const;
  const Hash128& sample_key();
  void write_taps();
  void keep_observed();
  void collect_training();
  void check_finite(std::size_t unit) const;
  const std::vector<std::size_t>& upstream(std::size_t unit);
  void replay_shares(std::size_t unit, const ReportShares& shares);
  ReportShares shares_to_store(std::size_t unit);

  PassShared& shared_;
  const PhasePlan& plan_;
  std::vector<UnitStats>& stats_;
  std::vector<Status> status_;
  std::vector<PortValues> inputs_, outputs_;
  // This sample's report share per unit (null: none), and for cacheable units every unit
  // upstream of them (computed when first needed).
  std::vector<Json> shares_;
  std::size_t share_count_ = 0;  // non-null shares_: none, and a store need not walk upstream
  std::vector<std::vector<std::size_t>> upstream_;
  std::vector<char> upstream_ready_;
  std::vector<char> gate_passed_;
  const SampleInfo* sample_ = nullptr;
  SampleResult* result_ = nullptr;
  bool key_ready_ = false;
  Hash128 sample_key_;
  bool stop_sample_ = false;
  std::size_t worker_ = 0;
  WorkerSlot* slot_ = nullptr;  // under a supervisor: this worker's slot on its board
};

}  // namespace homesight::exec
