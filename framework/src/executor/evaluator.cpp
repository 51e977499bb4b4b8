#include "executor/evaluator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <new>

#include "homesight/types/frame.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"

namespace homesight::exec {

namespace {
// Counts one process() call and its duration, also when it throws.
// Also adds it to the sample's node time (`sample_ms`; null for the source, which is not counted).
class CallTimer {
 public:
  CallTimer(UnitStats& stats, double* sample_ms)
      : stats_(stats), sample_ms_(sample_ms), start_(std::chrono::steady_clock::now()) {}
  ~CallTimer() {
    const float ms = std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - start_).count();
    ++stats_.calls;
    stats_.durations_ms.push_back(ms);
    if (sample_ms_) *sample_ms_ += ms;
  }

 private:
  UnitStats& stats_;
  double* sample_ms_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

SampleEvaluator::SampleEvaluator(PassShared& shared, std::vector<UnitStats>& stats, std::size_t worker)
    : shared_(shared), plan_(shared.plan), stats_(stats), worker_(worker) {
  if (shared.isolation && shared.isolation->board && worker < std::size_t(kMaxWorkerSlots))
    slot_ = &shared.isolation->board->slots[worker];
  const std::size_t n = plan_.units.size();
  status_.assign(n, Pending);
  inputs_.reserve(n);
  outputs_.reserve(n);
  for (const auto& u : plan_.units) {
    inputs_.emplace_back(&u.inst->contract->inputs());
    outputs_.emplace_back(&u.inst->contract->outputs());
  }
  gate_passed_.assign(plan_.gates, 0);
  shares_.assign(n, Json());
  upstream_.resize(n);
  upstream_ready_.assign(n, 0);
}

const std::vector<std::size_t>& SampleEvaluator::upstream(std::size_t unit) {
  if (!upstream_ready_[unit]) {
    std::vector<char> seen(plan_.units.size(), 0);
    std::vector<std::size_t> todo{unit}, found;
    while (!todo.empty()) {
      const std::size_t u = todo.back();
      todo.pop_back();
      for (const auto& slot : plan_.units[u].inputs)
        for (const Edge& e : slot)
          if (!seen[e.unit]) {
            seen[e.unit] = 1;
            found.push_back(e.unit);
            todo.push_back(e.unit);
          }
    }
    std::sort(found.begin(), found.end());
    upstream_[unit] = std::move(found);
    upstream_ready_[unit] = 1;
  }
  return upstream_[unit];
}

// A hit skips the unit and everything upstream that nothing else asks for: their shares come
// from the entry, matched by static key (which names a unit's computation, not its name, so an
// entry written by another pipeline matches too). A unit that already has its share keeps it.
void SampleEvaluator::replay_shares(std::size_t unit, const ReportShares& shares) {
  if (shares.empty()) return;
  auto take = [&](std::size_t u) {
    if (!shares_[u].is_null()) return;
    for (const auto& [key, share] : shares)
      if (key == plan_.units[u].static_key) {
        shares_[u] = share;
        ++share_count_;
        return;
      }
  };
  take(unit);
  for (std::size_t u : upstream(unit)) take(u);
}

// Every unit upstream of `unit` has been reached (run or replayed) when `unit` ran.
ReportShares SampleEvaluator::shares_to_store(std::size_t unit) {
  ReportShares out;
  if (share_count_ == 0) return out;
  if (!shares_[unit].is_null()) out.emplace_back(plan_.units[unit].static_key, shares_[unit]);
  for (std::size_t u : upstream(unit))
    if (!shares_[u].is_null()) out.emplace_back(plan_.units[u].static_key, shares_[u]);
  return out;
}

const Hash128& SampleEvaluator::sample_key() {
  if (!key_ready_) {
    const Instance& src = *plan_.units[0].inst;
    sample_key_ = Hasher().add(plan_.units[0].static_key).add(src.sample_hashes[sample_->index]).done();
    key_ready_ = true;
  }
  return sample_key_;
}

void SampleEvaluator::evaluate(const SampleInfo& sample, SampleResult& result) {
  sample_ = &sample;
  result_ = &result;
  result.index = sample.index;
  key_ready_ = false;
  stop_sample_ = false;
  std::fill(gate_passed_.begin(), gate_passed_.end(), 0);
  if (shared_.taps) result.tap_lines.assign(shared_.taps->size(), std::string());
  result.report_shares.clear();
  share_count_ = 0;

  result.ran = !shared_.abort.load(std::memory_order_relaxed);
  // A sample the supervisor took out (it crashed or hung an earlier worker) is a failed sample.
  const SkippedSample* skipped = shared_.isolation ? shared_.isolation->find(shared_.pass, sample.index) : nullptr;
  if (skipped && result.ran) {
    result.errors.push_back(
        SampleError{plan_.label, sample.id, sample.index, skipped->node, ErrorCategory::Internal, skipped->reason});
    stop_sample_ = true;
  }
  if (slot_) {
    isolation::ensure_thread_altstack();
    isolation::set_thread_slot(std::int32_t(worker_));
    isolation::copy_text(slot_->sample_id, sizeof slot_->sample_id, sample.id);
    slot_->node[0] = '\0';
    slot_->pass.store(std::int32_t(shared_.pass));
    slot_->since_ns.store(isolation::now_ns());
    slot_->sample.store(std::int64_t(sample.index));
  }
  std::exception_ptr unexpected;  // node errors are caught per node; this is for the framework's own
  try {
    if (result.ran && !stop_sample_) {
      if (plan_.is_fit()) {
        collect_training();
      } else {
        for (std::size_t r : plan_.roots) {
          demand(r);
          if (stop_sample_) break;
        }
        if (shared_.taps && !stop_sample_) write_taps();
        if (shared_.observe) keep_observed();
      }
    }
  } catch (...) {
    unexpected = std::current_exception();
  }

  if (slot_) slot_->sample.store(-1);
  // Samples that did not reach an ordered node still let the next sample through.
  for (std::size_t u = 0; u < plan_.units.size(); ++u) {
    const int g = plan_.units[u].gate;
    if (g >= 0 && !gate_passed_[g]) shared_.gates[g]->pass(sample.index);
  }
  // Report shares count in the run only (every pass starts with Node::reset).
  for (std::size_t u = 0; u < plan_.units.size(); ++u) {
    if (shares_[u].is_null()) continue;
    if (!plan_.is_fit()) result.report_shares.emplace_back(u, std::move(shares_[u]));
    shares_[u] = Json();
  }
  // Drop this sample's values now rather than when the next sample overwrites them.
  for (std::size_t u = 0; u < plan_.units.size(); ++u) {
    if (status_[u] == Pending) continue;
    status_[u] = Pending;
    for (std::size_t i = 0; i < outputs_[u].ports().size(); ++i) outputs_[u].slot_values(i).clear();
    for (std::size_t i = 0; i < inputs_[u].ports().size(); ++i) inputs_[u].slot_values(i).clear();
  }
  if (unexpected) std::rethrow_exception(unexpected);
}

bool SampleEvaluator::demand(std::size_t unit) {
  if (status_[unit] != Pending) return status_[unit] == Ok;
  if (stop_sample_) return false;
  const UnitPlan& u = plan_.units[unit];
  if (u.cacheable && shared_.cache) {
    const Hash128 key = Hasher().add(u.static_key).add(sample_key()).done();
    ReportShares shares;
    if (shared_.cache->load_outputs(key, u.inst->contract->outputs(), u.inst->output_ops, outputs_[unit], shares)) {
      replay_shares(unit, shares);
      ++stats_[u.inst->id].cache_hits;
      status_[unit] = Ok;
      return true;
    }
  }
  if (!gather_inputs(unit, inputs_[unit])) {
    status_[unit] = Failed;  // upstream failed: this node is not called for the sample
    return false;
  }
  return run_unit(unit);
}

bool SampleEvaluator::gather_inputs(std::size_t unit, PortValues& in) {
  const UnitPlan& u = plan_.units[unit];
  for (std::size_t slot = 0; slot < u.inputs.size(); ++slot) {
    auto& values = in.slot_values(slot);
    values.clear();
    for (const Edge& e : u.inputs[slot]) {
      if (!demand(e.unit)) return false;
      const auto& produced = outputs_[e.unit].slot_values(e.port);
      if (!produced.empty()) values.push_back(produced.front());
    }
  }
  return true;
}

bool SampleEvaluator::run_unit(std::size_t unit) {
  const UnitPlan& u = plan_.units[unit];
  Instance& inst = *u.inst;
  PortValues& out = outputs_[unit];
  if (u.gate >= 0) shared_.gates[u.gate]->wait_turn(sample_->index);
  if (slot_) isolation::copy_text(slot_->node, sizeof slot_->node, inst.name);
  // A hit downstream may have replayed this unit's share from its entry; running, the unit makes
  // its own, and the share must not hold both.
  if (!shares_[unit].is_null()) {
    shares_[unit] = Json();
    --share_count_;
  }
  bool ok = false;
  try {
    ProcessContext ctx(*sample_, inputs_[unit], out, inst.name, inst.artifact_dir, plan_.is_fit(), &shares_[unit]);
    {
      CallTimer timer(stats_[inst.id], unit == 0 ? nullptr : &result_->node_ms);
      inst.node->process(ctx);
    }
    check_outputs(unit);
    check_finite(unit);
    ok = true;
  } catch (const Error& e) {
    fail(unit, e);
  } catch (const std::bad_alloc&) {
    // Under --max-memory (an address-space limit) this is the limit, not a bug in the node.
    fail(unit,
         data_error("ran out of memory (std::bad_alloc) on this sample; under --max-memory the limit was reached"));
  } catch (const std::exception& e) {
    fail(unit, internal_error(e.what()));
  } catch (...) {
    fail(unit, internal_error("unknown exception"));
  }
  if (!shares_[unit].is_null()) ++share_count_;
  if (u.gate >= 0) {
    shared_.gates[u.gate]->pass(sample_->index);
    gate_passed_[u.gate] = 1;
  }
  if (!ok) {
    status_[unit] = Failed;
    return false;
  }
  if (u.cacheable && shared_.cache) {
    const Hash128 key = Hasher().add(u.static_key).add(sample_key()).done();
    try {
      shared_.cache->store_outputs(key, inst.contract->outputs(), inst.output_ops, out, shares_to_store(unit));
    } catch (...) {
      // A value that will not serialize only costs a future cache miss.
    }
  }
  status_[unit] = Ok;
  return true;
}

void SampleEvaluator::check_outputs(std::size_t unit) const {
  const UnitPlan& u = plan_.units[unit];
  for (std::size_t port : u.required_outputs)
    if (outputs_[unit].slot_values(port).empty()) {
      const std::string& name = u.inst->contract->outputs()[port].name;
      throw data_error("produced no value on output '" + name + "'").port(name);
    }
}

// A camera pose places every point of its frame in the map: all zeros, NaN or 1e30 (a bad
// bag, a broken odometry) would place them nowhere, silently. Every reader's frames are checked
// here, at the node that made them.
namespace {
void check_pose(const Frame& f, const std::string& port) {
  if (!f.has_pose) return;
  const Eigen::Matrix4d& m = f.camera_pose.matrix();
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const char* why = nullptr;
  if (!m.allFinite())
    why = "has a non-finite value";
  else if (!m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-6))
    why = "has a last row other than 0 0 0 1";
  else if (!(r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-3) || !(r.determinant() > 0))
    why = "has a rotation that is not one (not orthonormal, or a reflection)";
  else if (m.topRightCorner<3, 1>().norm() > 1e6)
    why = "is more than 1e6 m from the origin";
  if (why)
    throw data_error("output '" + port + "': the frame's camera pose " + why + ", not a rigid transform in metres")
        .port(port);
}
}  // namespace

// A NaN feature or score would poison every distance and vote downstream without a trace: it
// fails the sample at the node that made it (docs/reliability.md).
void SampleEvaluator::check_finite(std::size_t unit) const {
  const auto& ports = plan_.units[unit].inst->contract->outputs();
  for (std::size_t port = 0; port < ports.size(); ++port) {
    const auto& values = outputs_[unit].slot_values(port);
    if (values.empty()) continue;
    const std::string& name = ports[port].name;
    // One vector (`item` < 0), or item `item` of a list of `kind` ("histogram", "scores").
    auto scan = [&](const Eigen::VectorXf& v, const char* kind, long item) {
      for (Eigen::Index i = 0; i < v.size(); ++i) {
        if (std::isfinite(v[i])) continue;
        const std::string where =
            item < 0 ? "has" : std::string("holds, in ") + kind + " " + std::to_string(item) + ",";
        throw data_error("output '" + name + "' " + where + " a non-finite value (" + std::to_string(v[i]) +
                         ") at index " + std::to_string(i))
            .port(name);
      }
    };
    const Value& v = values.front();
    if (v.is<Frame>())
      check_pose(v.get<Frame>(), name);
    else if (v.is<Histogram>())
      scan(v.get<Histogram>().bins, "histogram", -1);
    else if (v.is<Scores>())
      scan(v.get<Scores>().values, "scores", -1);
    else if (v.is<Histograms>())
      for (std::size_t k = 0; k < v.get<Histograms>().size(); ++k)
        scan(v.get<Histograms>()[k].bins, "histogram", long(k));
    else if (v.is<ScoresList>())
      for (std::size_t k = 0; k < v.get<ScoresList>().size(); ++k)
        scan(v.get<ScoresList>()[k].values, "scores", long(k));
  }
}

void SampleEvaluator::fail(std::size_t unit, Error e) {
  const Instance& inst = *plan_.units[unit].inst;
  if (e.node().empty()) e.node(inst.name);
  if (e.sample().empty()) e.sample(sample_->id);
  result_->errors.push_back(
      SampleError{plan_.label, sample_->id, sample_->index, inst.name, e.category(), e.message()});
  if (shared_.on_error == OnError::Abort) {
    shared_.abort_with(sample_->index, e);
    stop_sample_ = true;
  }
}

void SampleEvaluator::write_taps() {
  const auto& taps = *shared_.taps;
  for (std::size_t t = 0; t < taps.size(); ++t) {
    const TapPlan& tap = taps[t];
    if (status_[tap.unit] != Ok) continue;
    const auto& values = outputs_[tap.unit].slot_values(tap.port);
    if (values.empty()) continue;
    std::string& lines = result_->tap_lines[t];
    try {
      const Value& v = values.front();
      Json value = tap.ops && tap.ops->to_json ? tap.ops->to_json(v) : Json(nullptr);
      auto line = [&](std::size_t item, const Json& j) {
        Json row = Json::object();
        row["sample"] = sample_->id;
        row["item"] = item;
        row["type"] = v.type();
        row["value"] = j;
        lines += row.dump(-1, ' ', false, Json::error_handler_t::replace);
        lines += '\n';
      };
      if (tap.ops && tap.ops->is_list && value.is_array()) {
        for (std::size_t k = 0; k < value.size(); ++k) line(k, value[k]);
      } else {
        line(0, value);
      }
    } catch (const std::exception& e) {
      lines.clear();
      fail(tap.unit, data_error(std::string("tap '") + tap.name + "': " + e.what()));
    }
  }
}

void SampleEvaluator::keep_observed() {
  const auto& observe = *shared_.observe;
  result_->observed.assign(observe.size(), Value());
  for (std::size_t k = 0; k < observe.size(); ++k) {
    const TapPlan& o = observe[k];
    if (status_[o.unit] != Ok) continue;
    const auto& values = outputs_[o.unit].slot_values(o.port);
    if (!values.empty()) result_->observed[k] = values.front();
  }
}

void SampleEvaluator::collect_training() {
  const std::size_t targets = plan_.fit_targets.size();
  result_->training.resize(targets);
  result_->has_training.assign(targets, 0);
  for (std::size_t t = 0; t < targets && !stop_sample_; ++t) {
    const std::size_t unit = plan_.fit_targets[t];
    // Not one of the samples this node fits on: nothing of it is computed for the node (and when
    // no target of the wave wants the sample, the source does not produce it at all).
    const NodeConfig* cfg = plan_.units[unit].inst->config;
    if (cfg && cfg->fit_every > 1 && sample_->index % std::size_t(cfg->fit_every) != 0) continue;
    TrainingSample& ts = result_->training[t];
    ts.info = *sample_;
    ts.inputs = PortValues(&plan_.units[unit].inst->contract->inputs());
    result_->has_training[t] = gather_inputs(unit, ts.inputs) && !stop_sample_;
    if (!result_->has_training[t]) ts.inputs = PortValues();
  }
}

}  // namespace homesight::exec
