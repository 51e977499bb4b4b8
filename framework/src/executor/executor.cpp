// homesight::run — the two phases (docs/architecture.md): fit every trainable node (from the cache when
// its state is there), then stream the run source through everything; then write the run
// directory.
#include "homesight/runtime/executor.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <deque>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include "executor/cache_store.h"
#include "executor/evaluator.h"
#include "executor/files.h"
#include "executor/fit_pool.h"
#include "executor/plan.h"
#include "executor/progress.h"
#include "executor/run_outputs.h"
#include "executor/sample_stream.h"
#include "executor/taps.h"

namespace fs = std::filesystem;

namespace homesight {

namespace exec {
namespace {

// Runs `f`, turning anything it throws into an Error that names the node.
template <class F>
void as_node_error(const std::string& node, F&& f) {
  try {
    f();
  } catch (Error& e) {
    if (e.node().empty()) e.node(node);
    throw;
  } catch (const std::exception& e) {
    throw internal_error(e.what()).node(node);
  }
}

// A node's results.json entry: its report, then what its fit found (keys the report lacks).
Json with_fit_report(Json report, const Json& fit) {
  if (!fit.is_object() || fit.empty()) return report;
  if (report.is_null()) return fit;
  if (!report.is_object()) return report;
  for (const auto& [key, value] : fit.items())
    if (!report.contains(key)) report[key] = value;
  return report;
}

std::string default_out_dir(const std::string& pipeline) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  return "runs/" + (pipeline.empty() ? std::string("pipeline") : pipeline) + "-" + stamp;
}

class Executor {
 public:
  Executor(const Graph& graph, const Registry& registry, const RunOptions& options)
      : graph_(graph), registry_(registry), options_(options), cache_(options.cache_dir) {
    threads_ = static_cast<std::size_t>(options.threads > 0 ? options.threads : std::max(1, graph.settings.threads));
    policy_ = options.on_error >= 0 ? static_cast<OnError>(options.on_error) : graph.settings.on_error;
    out_dir_ = options.out_dir.empty() ? default_out_dir(graph.name) : options.out_dir;
    use_cache_ = options.use_cache && !options.cache_dir.empty();
  }

  RunSummary run();

 private:
  const SourceConfig& find_source(const std::string& name, const char* role) const;
  void prepare_run_dir();
  void instantiate();
  Instance make_instance(const std::string& name, const std::string& type, const NodeType* nt, const Json& params,
                         bool is_source, int cache_setting);
  void enumerate(Instance& source);
  void reset_all();
  void fit_phase();
  void fit_wave(const std::vector<std::size_t>& wave);
  void run_phase();
  StreamOutcome execute_pass(const PhasePlan& plan, Instance& source, const std::vector<TapPlan>* taps,
                             const std::function<void(SampleResult&)>& on_result,
                             const std::atomic<bool>* enough = nullptr, bool live = false);
  bool load_given_state(const std::vector<std::size_t>& wave);
  const SampleInfo* live_sample(std::size_t index);
  RunSummary finish();

  const Graph& graph_;
  const Registry& registry_;
  const RunOptions& options_;
  CacheStore cache_;
  std::size_t threads_ = 1;
  OnError policy_ = OnError::Skip;
  std::string out_dir_;
  bool use_cache_ = true;

  const SourceConfig* run_source_cfg_ = nullptr;
  const SourceConfig* fit_source_cfg_ = nullptr;
  std::vector<TapPlan> taps_;
  std::vector<TapPlan> observe_;
  // A live run's samples as they arrived (a deque: workers hold references while it grows).
  std::deque<SampleInfo> live_samples_;
  std::mutex live_mutex_;
  std::vector<Instance> sources_;  // in graph.sources order, only those a phase streams
  std::vector<Instance> nodes_;    // graph.nodes order
  Instance* run_source_ = nullptr;
  Instance* fit_source_ = nullptr;
  std::vector<std::vector<UnitStats>> stats_;  // [worker][instance id]
  std::unique_ptr<TapFiles> tap_files_;

  std::vector<SampleError> errors_;
  std::size_t failed_ = 0;
  std::size_t samples_ = 0;
  // Wall time of the phases, and each run sample's node time: results.json `timing`.
  double fit_wall_ms_ = 0, run_wall_ms_ = 0;
  std::vector<double> run_sample_ms_;
  bool interrupted_ = false;
  std::optional<Error> abort_error_;
};

const SourceConfig& Executor::find_source(const std::string& name, const char* role) const {
  if (const SourceConfig* s = graph_.find_source(name)) return *s;
  std::vector<std::string> names;
  for (const auto& s : graph_.sources) names.push_back(s.name);
  throw config_error(std::string("the ") + role + " source '" + name + "' is not among the pipeline's sources" +
                     did_you_mean(name, names));
}

RunSummary Executor::run() {
  // Everything that can be checked without running is checked first.
  run_source_cfg_ = &find_source(graph_.settings.run_source, "run");
  bool trainable = false;
  for (const auto& n : graph_.nodes) {
    const NodeType* nt = n.node_type ? n.node_type : registry_.find_node(n.type);
    if (!nt) throw config_error("unknown node type '" + n.type + "'").node(n.name).at(n.location);
    trainable |= nt->contract.is_trainable();
  }
  if (trainable) fit_source_cfg_ = &find_source(graph_.settings.fit_source, "fit");
  taps_ = resolve_taps(options_.taps, graph_, *run_source_cfg_, registry_);
  observe_ = resolve_taps(options_.observe, graph_, *run_source_cfg_, registry_);
  const bool live = bool(options_.live_next);
  if (live && fit_source_cfg_ == run_source_cfg_)
    throw config_error("a live run needs a fit source other than its run source '" + run_source_cfg_->name + "'");

  prepare_run_dir();
  instantiate();
  try {
    if (!live && !options_.fit_only) enumerate(*run_source_);
    if (fit_source_ && options_.state_dir.empty()) enumerate(*fit_source_);
    const auto t0 = std::chrono::steady_clock::now();
    fit_phase();
    const auto t1 = std::chrono::steady_clock::now();
    fit_wall_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (!interrupted_ && !abort_error_ && !options_.fit_only) run_phase();
    run_wall_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  } catch (...) {
    // Keep what finished, then report the error that stopped the run.
    try {
      finish();
    } catch (...) {}
    throw;
  }
  RunSummary summary = finish();
  if (abort_error_) throw *abort_error_;
  return summary;
}

void Executor::prepare_run_dir() {
  std::error_code ec;
  fs::create_directories(out_dir_ + "/state", ec);
  fs::create_directories(out_dir_ + "/artifacts", ec);
  if (ec) throw internal_error("cannot create the run directory '" + out_dir_ + "': " + ec.message());
  fs::remove(out_dir_ + "/INTERRUPTED", ec);  // an earlier attempt's marker; this one writes its own
  write_file_atomic(out_dir_ + "/config.resolved.yaml", graph_.resolved_yaml);
  write_json_file(out_dir_ + "/plugins.json", plugins_json(options_.plugins));
}

Instance Executor::make_instance(const std::string& name, const std::string& type, const NodeType* nt,
                                 const Json& params, bool is_source, int cache_setting) {
  if (!nt) nt = registry_.find_node(type);
  if (!nt) throw config_error("unknown node type '" + type + "'").node(name);
  Instance inst;
  inst.name = name;
  inst.type = type;
  inst.is_source = is_source;
  inst.contract = &nt->contract;
  inst.artifact_dir = out_dir_ + "/artifacts/" + name;
  as_node_error(name, [&] {
    inst.node = registry_.create(type);
    if (is_source) {
      inst.source = dynamic_cast<SourceNode*>(inst.node.get());
      if (!inst.source) throw config_error("node type '" + type + "' is not a source");
    }
    inst.node->configure(Params(name, params, &registry_));
  });
  inst.base_key = base_key(type, *nt, params, options_.plugins);
  describe_outputs(inst, registry_, cache_setting);
  return inst;
}

void Executor::instantiate() {
  for (const auto& s : graph_.sources) {
    const bool used = &s == run_source_cfg_ || &s == fit_source_cfg_;
    if (used) sources_.push_back(make_instance(s.name, s.type, s.node_type, s.params, true, 0));
  }
  for (auto& s : sources_) {
    if (s.name == run_source_cfg_->name) run_source_ = &s;
    if (fit_source_cfg_ && s.name == fit_source_cfg_->name) fit_source_ = &s;
  }
  for (const auto& n : graph_.nodes)
    nodes_.push_back(make_instance(n.name, n.type, n.node_type, n.params, false, n.cache));
  for (std::size_t k = 0; k < nodes_.size(); ++k) nodes_[k].config = &graph_.nodes[k];
  std::size_t id = 0;
  for (auto& s : sources_) s.id = id++;
  for (auto& n : nodes_) n.id = id++;
  stats_.assign(threads_, std::vector<UnitStats>(id));
}

void Executor::enumerate(Instance& source) {
  if (source.enumerated) return;
  as_node_error(source.name, [&] { source.samples = source.source->enumerate(); });
  for (std::size_t i = 0; i < source.samples.size(); ++i) source.samples[i].index = i;
  if (use_cache_) {
    source.sample_hashes.reserve(source.samples.size());
    for (const auto& s : source.samples)
      source.sample_hashes.push_back(Hasher()
                                         .add(s.id)
                                         .add(s.identity)
                                         .add(s.sequence)
                                         .add_u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(s.view)))
                                         .add(s.meta.dump(-1, ' ', false, Json::error_handler_t::replace))
                                         .done());
  }
  source.enumerated = true;
}

void Executor::reset_all() {
  for (auto& s : sources_) as_node_error(s.name, [&] { s.node->reset(); });
  for (auto& n : nodes_) as_node_error(n.name, [&] { n.node->reset(); });
}

const SampleInfo* Executor::live_sample(std::size_t index) {
  SampleInfo s;
  if (!options_.live_next(index, s)) return nullptr;
  s.index = index;
  std::lock_guard<std::mutex> lock(live_mutex_);
  live_samples_.push_back(std::move(s));
  return &live_samples_.back();
}

StreamOutcome Executor::execute_pass(const PhasePlan& plan, Instance& source, const std::vector<TapPlan>* taps,
                                     const std::function<void(SampleResult&)>& on_result,
                                     const std::atomic<bool>* enough, bool live) {
  PassShared shared(plan, use_cache_ && !live ? &cache_ : nullptr, policy_, taps);
  if (!plan.is_fit() && !observe_.empty()) shared.observe = &observe_;
  shared.isolation = options_.isolation;
  shared.pass = plan.is_fit() ? PassKind::Fit : PassKind::Run;
  std::vector<std::unique_ptr<SampleEvaluator>> evaluators;
  for (std::size_t w = 0; w < threads_; ++w)
    evaluators.push_back(std::make_unique<SampleEvaluator>(shared, stats_[w], w));
  const std::string label =
      options_.progress_context.empty() ? plan.label : options_.progress_context + ", " + plan.label;
  ProgressBar bar(options_.progress, label, source.samples.size(), options_.progress_log_seconds);
  std::size_t done = 0, ran = 0;
  auto evaluate = [&](std::size_t worker, const SampleInfo& s, SampleResult& r) { evaluators[worker]->evaluate(s, r); };
  auto complete = [&](SampleResult& r) {
    if (!r.errors.empty()) {
      ++failed_;
      for (auto& e : r.errors) errors_.push_back(std::move(e));
    }
    if (r.ran) {
      ++ran;
      on_result(r);
    }
    bar.update(++done);
  };
  const std::vector<SampleInfo>& samples = source.samples;
  auto sample_at = [&](std::size_t i) -> const SampleInfo* {
    if (live) return live_sample(i);
    return i < samples.size() ? &samples[i] : nullptr;
  };
  // A fit pass whose every target fits on every Nth sample does real work on those alone.
  std::size_t spacing = 0;
  for (std::size_t u : plan.fit_targets) {
    const NodeConfig* cfg = plan.units[u].inst->config;
    const std::size_t every = cfg && cfg->fit_every > 1 ? std::size_t(cfg->fit_every) : 1;
    spacing = spacing ? std::min(spacing, every) : every;
  }
  StreamOutcome outcome = stream_samples(sample_at, threads_, options_.stop, shared.abort, evaluate, complete, enough,
                                         std::max<std::size_t>(spacing, 1));
  outcome.completed = ran;  // not those an abort skipped
  bar.finish();
  if (outcome.interrupted) interrupted_ = true;
  if (shared.first_error && !abort_error_) abort_error_ = *shared.first_error;
  return outcome;
}

// Trainable nodes are fitted in waves: every node whose upstream trainable nodes are all fitted
// joins the wave, and one pass over the fit source feeds all of them (three classifiers on the
// same features read the training set once, not three times). A wave holding a node that fits on
// a subset (`fit_every` > 1) defers the nodes that need every sample to a later wave when they
// can wait: the subset's pass then produces only the subset (a vocabulary learnt from every 10th
// view, then the classifiers on its words and the others in one full pass, not two).
void Executor::fit_phase() {
  const std::size_t n = nodes_.size();
  std::map<std::string, std::size_t> index_of;
  for (std::size_t k = 0; k < n; ++k) index_of[graph_.nodes[k].name] = k;
  // upstream[k]: the trainable nodes that feed trainable node k, directly or not (nodes only read
  // earlier nodes). Only trainable nodes get a walk: memory stays linear in a 10,000-node graph.
  std::map<std::size_t, std::vector<std::size_t>> upstream;
  std::vector<char> seen(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!nodes_[k].contract->is_trainable()) continue;
    std::fill(seen.begin(), seen.end(), 0);
    std::vector<std::size_t> todo{k};
    auto& feeds = upstream[k];
    while (!todo.empty()) {
      const std::size_t u = todo.back();
      todo.pop_back();
      for (const auto& binding : graph_.nodes[u].inputs)
        for (const auto& ref : binding.from) {
          if (ref.node == kSourceRef) continue;
          const auto it = index_of.find(ref.node);
          if (it == index_of.end() || it->second >= u || seen[it->second]) continue;  // build_plan reports it
          seen[it->second] = 1;
          todo.push_back(it->second);
          if (nodes_[it->second].contract->is_trainable()) feeds.push_back(it->second);
        }
    }
  }
  // Earliest wave of each node (its deepest chain of trainable nodes upstream) and the latest its
  // trainable dependents allow; `upstream` is in graph order, and a node reads only earlier ones.
  std::map<std::size_t, std::size_t> wave_of, latest;
  std::size_t last = 0;
  for (const auto& [k, feeds] : upstream) {
    std::size_t w = 0;
    for (std::size_t j : feeds) w = std::max(w, wave_of[j] + 1);
    wave_of[k] = w;
    last = std::max(last, w);
  }
  for (const auto& [k, w] : wave_of) latest[k] = last;
  for (auto it = upstream.rbegin(); it != upstream.rend(); ++it)
    for (std::size_t j : it->second) latest[j] = std::min(latest[j], latest[it->first] - 1);
  auto subset = [&](std::size_t k) { return graph_.nodes[k].fit_every > 1; };
  for (std::size_t w = 0; w < last; ++w) {
    bool has_subset = false;
    for (const auto& [k, at] : wave_of) has_subset = has_subset || (at == w && subset(k));
    if (!has_subset) continue;
    for (auto& [k, at] : wave_of)
      if (at == w && !subset(k) && latest[k] > w) at = latest[k];
  }
  for (std::size_t w = 0; w <= last && !wave_of.empty(); ++w) {
    std::vector<std::size_t> wave;
    for (const auto& [k, at] : wave_of)
      if (at == w && !nodes_[k].trained) wave.push_back(k);
    if (wave.empty()) continue;
    fit_wave(wave);
    if (interrupted_ || abort_error_) return;
  }
}

// RunOptions::state_dir: every node of the wave from its file there, or a config error.
bool Executor::load_given_state(const std::vector<std::size_t>& wave) {
  if (options_.state_dir.empty()) return false;
  for (std::size_t k : wave) {
    Instance& node = nodes_[k];
    std::string state;
    const std::string a = options_.state_dir + "/" + node.name + ".bin",
                      b = options_.state_dir + "/state/" + node.name + ".bin";
    std::string file = a;
    if (!read_file(a, state)) {
      file = b;
      if (!read_file(b, state))
        throw config_error("--state " + options_.state_dir + ": no state for trainable node '" + node.name +
                           "' (looked for " + a + " and " + b + ")")
            .node(node.name);
    }
    try {
      std::istringstream is(state);
      node.node->load_state(is);
    } catch (const std::exception& e) {
      throw config_error("--state: " + file + " does not load into node '" + node.name + "' (" + node.type +
                         "): " + e.what())
          .node(node.name);
    }
    node.trained = true;
    node.state_origin = "state_dir";
    write_file_atomic(out_dir_ + "/state/" + node.name + ".bin", state);
  }
  return true;
}

void Executor::fit_wave(const std::vector<std::size_t>& wave) {
  if (load_given_state(wave)) return;
  const PhasePlan keys = build_plan(graph_, nodes_, *fit_source_, wave, {}, use_cache_);
  // A state depends on the node, everything upstream of it (including the states of earlier
  // trainable nodes) and every sample of the fit source.
  Hash128 identity = use_cache_ ? source_identity(*fit_source_, keys.units[0].static_key) : Hash128{};
  // A model fitted without the training samples a supervisor took out is another model.
  if (use_cache_ && options_.isolation) {
    Hasher h;
    h.add(identity.hex());
    bool any = false;
    for (const auto& s : options_.isolation->skipped)
      if (s.pass == PassKind::Fit) h.add_u64(s.index), any = true;
    if (any) identity = h.done();
  }
  std::vector<std::size_t> to_fit;
  for (std::size_t k : wave) {
    Instance& node = nodes_[k];
    Hasher state_key;
    state_key.add("state").add(keys.units[k + 1].static_key).add(identity);
    if (graph_.nodes[k].fit_every > 1) state_key.add("fit_every").add_u64(std::uint64_t(graph_.nodes[k].fit_every));
    node.state_key = state_key.done();
    std::string state;
    if (use_cache_ && cache_.load_state(node.state_key, node.type, state, node.fit_report)) {
      try {
        std::istringstream is(state);
        node.node->load_state(is);
        node.trained = true;
        node.state_origin = "cache";
        write_file_atomic(out_dir_ + "/state/" + node.name + ".bin", state);
      } catch (...) {
        // An unreadable state is a miss: fit again (and overwrite it).
      }
    }
    if (!node.trained) to_fit.push_back(k);
  }
  if (to_fit.empty()) return;
  const PhasePlan plan =
      to_fit.size() == wave.size() ? keys : build_plan(graph_, nodes_, *fit_source_, to_fit, {}, use_cache_);

  // Each node sees each training sample as it completes (in sample order) and the sample is
  // dropped at once: what a node keeps of it is the node's business.
  struct Target {
    Instance* node;
    std::chrono::duration<double, std::milli> time{0};
    std::exception_ptr failure;  // thrown by fit_sample: no later sample is offered
    bool enough = false;         // fit_sample said so: no later sample is offered
  };
  std::vector<Target> targets;
  for (std::size_t k : to_fit) targets.push_back({&nodes_[k], {}, nullptr, false});
  std::atomic<bool> all_enough{false};
  auto timed = [](Target& t, auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    as_node_error(t.node->name, f);
    t.time += std::chrono::steady_clock::now() - t0;
  };
  reset_all();
  for (auto& t : targets) timed(t, [&] { t.node->node->fit_start(); });
  execute_pass(
      plan, *fit_source_, nullptr,
      [&](SampleResult& r) {
        for (std::size_t i = 0; i < targets.size(); ++i) {
          if (i >= r.has_training.size() || !r.has_training[i]) continue;
          Target& t = targets[i];
          if (!t.failure && !t.enough) {
            try {
              timed(t, [&] { t.enough = !t.node->node->fit_sample(r.training[i]); });
            } catch (...) {
              t.failure = std::current_exception();
            }
          }
          r.training[i] = TrainingSample();
        }
        bool done = true;
        for (const auto& t : targets) done = done && (t.enough || t.failure);
        if (done) all_enough = true;
      },
      &all_enough);
  if (interrupted_ || abort_error_) return;
  for (auto& t : targets)
    if (t.failure) std::rethrow_exception(t.failure);
  // The wave's nodes do not read one another: their fit_finish() calls run side by side, up to
  // the run's thread count, while states, reports and cache entries are kept in graph order.
  fit_side_by_side(
      targets.size(), threads_, [&](std::size_t i) { timed(targets[i], [&] { targets[i].node->node->fit_finish(); }); },
      [&](std::size_t i) {
        Target& t = targets[i];
        Instance& node = *t.node;
        node.fit_ms = t.time.count();
        std::ostringstream os;
        as_node_error(node.name, [&] {
          node.node->save_state(os);
          node.fit_report = node.node->fit_report();
        });
        const std::string state = os.str();
        if (use_cache_) cache_.store_state(node.state_key, node.type, state, node.fit_report);
        node.trained = true;
        node.state_origin = "fit";
        write_file_atomic(out_dir_ + "/state/" + node.name + ".bin", state);
      });
}

void Executor::run_phase() {
  std::vector<std::size_t> tapped;
  for (const auto& t : taps_) tapped.push_back(t.unit);
  for (const auto& t : observe_) tapped.push_back(t.unit);
  const bool live = bool(options_.live_next);
  const PhasePlan plan = build_plan(graph_, nodes_, *run_source_, {}, tapped, use_cache_ && !live);
  reset_all();
  tap_files_ = std::make_unique<TapFiles>(out_dir_, taps_);
  run_sample_ms_.clear();
  run_sample_ms_.reserve(run_source_->samples.size());
  const StreamOutcome outcome = execute_pass(
      plan, *run_source_, &taps_,
      [&](SampleResult& r) {
        tap_files_->append(r);
        run_sample_ms_.push_back(r.node_ms);
        // A live sample is not in the enumerated list: look it up among those received.
        const SampleInfo* info = nullptr;
        if (live) {
          std::lock_guard<std::mutex> lock(live_mutex_);
          for (auto it = live_samples_.rbegin(); it != live_samples_.rend() && !info; ++it)
            if (it->index == r.index) info = &*it;
        } else {
          info = &run_source_->samples[r.index];
        }
        // In sample order, whether each share was computed now or replayed from the cache.
        bool failed = !r.errors.empty();             // a failed sample is counted once
        for (const auto& entry : r.report_shares) {  // not a structured binding: C++17 lambdas cannot capture one
          if (!info) break;
          Instance& inst = *plan.units[entry.first].inst;
          const Json& share = entry.second;
          try {
            as_node_error(inst.name, [&] { inst.node->add_to_report(*info, share); });
          } catch (const Error& e) {
            if (!failed) ++failed_;
            failed = true;
            errors_.push_back(SampleError{plan.label, info->id, info->index, inst.name, e.category(), e.message()});
          }
        }
        if (options_.on_sample && info) options_.on_sample(*info, r.observed, failed);
      },
      nullptr, live);
  samples_ = outcome.completed;
}

RunSummary Executor::finish() {
  // A file that cannot be written (a full disk) must not cost the others: every one is tried,
  // results.json last, and the first failure is reported after them.
  std::optional<Error> write_error;
  std::vector<std::string> write_failures;
  auto attempt = [&](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      write_failures.push_back(e.message());
      if (!write_error) write_error = e;
    }
  };
  if (tap_files_) {
    attempt([&] { tap_files_->commit(); });
    tap_files_.reset();
  }
  std::vector<const Instance*> all;
  for (const auto& s : sources_) all.push_back(&s);
  for (const auto& n : nodes_) all.push_back(&n);

  // Artifacts and reports; a node that throws here stops the run, but only after the files.
  std::optional<Error> late_error;
  auto guard = [&](const Instance& inst, auto&& f) {
    try {
      as_node_error(inst.name, f);
    } catch (const Error& e) {
      if (!late_error) late_error = e;
    }
  };
  Json reports = Json::object();
  Json node_timing = Json::object();  // the nodes' own wall times, out of their reports
  for (const Instance* inst : all) {
    guard(*inst, [&] {
      std::error_code ec;
      fs::create_directories(inst->artifact_dir, ec);
      inst->node->write_artifacts(inst->artifact_dir);
      if (fs::is_empty(inst->artifact_dir, ec)) fs::remove(inst->artifact_dir, ec);
    });
    guard(*inst, [&] {
      Json r = with_fit_report(inst->node->report(), inst->fit_report);
      if (r.is_object() && r.contains("timing")) {
        node_timing[inst->name] = std::move(r["timing"]);
        r.erase("timing");
      }
      if (!r.is_null()) reports[inst->name] = std::move(r);
    });
  }

  RunSummary summary;
  summary.samples = samples_;
  summary.failed = failed_;
  summary.interrupted = interrupted_;
  summary.out_dir = out_dir_;
  for (const Instance* inst : all) summary.profile.push_back(merge_profile(*inst, stats_));
  Json timing = timing_json(fit_wall_ms_, run_wall_ms_, run_sample_ms_, threads_);
  if (!node_timing.empty()) timing["nodes"] = std::move(node_timing);
  summary.results = {{"pipeline", graph_.name},     {"samples", samples_},         {"failed", failed_},
                     {"interrupted", interrupted_}, {"timing", std::move(timing)}, {"nodes", std::move(reports)}};
  // results.json last: a run directory that has it is complete (what --resume looks for).
  attempt([&] { write_json_file(out_dir_ + "/profile.json", profile_json(summary.profile, all)); });
  attempt([&] { write_json_file(out_dir_ + "/errors.json", errors_json(errors_)); });
  if (!write_failures.empty()) summary.results["write_errors"] = write_failures;
  try {
    write_json_file(out_dir_ + "/results.json", summary.results);
  } catch (const Error& e) {
    if (!write_error) write_error = e;
    // Without results.json the directory must still say that the run did not complete: a
    // one-line marker has a chance on a disk too full for results.json.
    const std::string marker = "interrupted: " + e.message() + "\n";
    const int fd = ::open((out_dir_ + "/INTERRUPTED").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd >= 0) {
      [[maybe_unused]] const ssize_t n = ::write(fd, marker.data(), marker.size());
      ::close(fd);
    }
  }
  if (options_.timing_table) print_timing_table(summary.profile);
  if (write_error) throw *write_error;
  if (late_error) throw *late_error;
  return summary;
}

}  // namespace
}  // namespace exec

RunSummary run(const Graph& graph, const Registry& registry, const RunOptions& options) {
  exec::Executor executor(graph, registry, options);
  return executor.run();
}

}  // namespace homesight
