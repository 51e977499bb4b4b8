#pragma once
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "homesight/contract.h"
#include "homesight/json.h"
#include "homesight/params.h"
#include "homesight/value.h"

namespace homesight {

// What the framework knows of one sample. Sources fill id/sequence/view/identity/meta; the
// framework assigns index (the position in source order, which `ordered` nodes follow).
struct SampleInfo {
  std::size_t index = 0;
  std::string id;              // e.g. the file stem; unique within a source
  std::string sequence;        // optional: the sequence (robot run) the sample belongs to
  int view = -1;               // optional: the view number within its sequence
  std::string identity;        // what makes this sample's data what it is (path+size+mtime, seed...):
                               // the cache keys on it
  Json meta = Json::object();  // ground truth and anything a source wants to pass along
};

// The values on a node's ports for one sample: one list per port, in contract order
// (a list of one for a single connection, several for a `multiple` port, none if unconnected).
class PortValues {
 public:
  PortValues() = default;
  explicit PortValues(const std::vector<PortSpec>* ports);

  bool has(const std::string& port) const;
  const Value& get(const std::string& port) const;               // exactly one value
  const std::vector<Value>& all(const std::string& port) const;  // every value (multiple)
  template <class T>
  const T& get(const std::string& port) const {
    return get(port).get<T>();
  }
  void set(const std::string& port, Value v);
  void add(std::size_t slot, Value v) { values_[slot].push_back(std::move(v)); }
  std::size_t slot(const std::string& port) const;  // throws for an unknown port
  const std::vector<PortSpec>& ports() const { return *ports_; }
  std::vector<Value>& slot_values(std::size_t i) { return values_[i]; }
  const std::vector<Value>& slot_values(std::size_t i) const { return values_[i]; }

 private:
  const std::vector<PortSpec>* ports_ = nullptr;
  std::vector<std::vector<Value>> values_;
};

// Handed to Node::process: this sample's inputs, a place for its outputs.
class ProcessContext {
 public:
  // `report`: where this sample's share of the node's report goes (null: kept in the context).
  ProcessContext(const SampleInfo& sample, const PortValues& in, PortValues& out, const std::string& node,
                 const std::string& artifact_dir, bool fitting = false, Json* report = nullptr)
      : sample_(sample),
        in_(in),
        out_(out),
        node_(node),
        artifact_dir_(artifact_dir),
        fitting_(fitting),
        report_(report ? report : &own_report_) {}

  const SampleInfo& sample() const { return sample_; }
  bool has(const std::string& port) const { return in_.has(port); }
  const Value& input(const std::string& port) const { return in_.get(port); }
  const std::vector<Value>& inputs(const std::string& port) const { return in_.all(port); }
  template <class T>
  const T& in(const std::string& port) const {
    return in_.get(port).get<T>();
  }
  void output(const std::string& port, Value v) { out_.set(port, std::move(v)); }
  template <class T>
  void out(const std::string& port, T v) {
    out_.set(port, Value::make<T>(std::move(v)));
  }
  const std::string& node() const { return node_; }
  // True while a fit pass collects training samples, false in the run. Only nodes whose contract
  // is `phase_aware()` may read it (training-only augmentation); the cache keys them by phase.
  bool fitting() const { return fitting_; }
  // A directory in the run directory where this node may write artifacts (created on demand).
  std::string artifact_dir() const;
  // This sample's share of the node's report (null until written): counts, warnings. The
  // executor keeps it with the node's cached outputs and hands it to Node::add_to_report in
  // sample order whether the sample ran or came from the cache, so a report never depends on
  // what was cached. A node's report must be built from these shares, not counted in process().
  Json& report() { return *report_; }

 private:
  const SampleInfo& sample_;
  const PortValues& in_;
  PortValues& out_;
  const std::string& node_;
  const std::string& artifact_dir_;
  bool fitting_ = false;
  Json own_report_;
  Json* report_;
};

// One training sample as a trainable node sees it in fit_sample().
struct TrainingSample {
  SampleInfo info;
  PortValues inputs;
};

class Node {
 public:
  virtual ~Node();
  // Called once after construction, with parameters already validated against the contract.
  virtual void configure(const Params& params);
  virtual void process(ProcessContext& ctx) = 0;

  // Trainable nodes learn by streaming, for training sets too big to keep (thousands of frames
  // of 10 MB each): fit_start(), then fit_sample() once per training sample in sample order,
  // then fit_finish(). A node keeps only what its model needs of each sample, so the executor
  // holds one sample at a time instead of the whole training set. fit_sample() returns false
  // once the node has seen enough (a floor calibration's first frames): it is offered no more
  // samples, and a fit pass whose nodes all have enough stops. A learner that needs every sample
  // at once derives from BatchLearner instead.
  virtual void fit_start();
  virtual bool fit_sample(const TrainingSample& sample);
  virtual void fit_finish();
  virtual void save_state(std::ostream& os) const;
  virtual void load_state(std::istream& is);

  // Before each pass over a source (fit passes, the run): forget per-pass state.
  virtual void reset();
  // In the run, once per sample that reached the node (ran, or came from the cache), in sample
  // order, from one thread at a time: the share ProcessContext::report() was given (never null).
  virtual void add_to_report(const SampleInfo& sample, const Json& share);
  // After fit_finish(): what fitting found that the state does not hold (samples
  // skipped, ...). It is kept with the cached state and added to report()'s keys in
  // results.json, so a model read from the cache reports what its fit found.
  virtual Json fit_report() const;
  // After the run: what goes into results.json under this node's name (null = nothing). Wall
  // times belong under the key "timing", which results.json moves to its own `timing` section
  // (everything else in results.json must not depend on the machine, threads or the cache).
  virtual Json report();
  // Artifacts (files) a node wants to write at the end of the run, into `dir`.
  virtual void write_artifacts(const std::string& dir);
};

// A trainable node that learns from the whole training set at once: the streaming calls gather
// the samples (their values are shared, not copied) and hand them to fit_all() at the end.
class BatchLearner : public Node {
 public:
  void fit_start() final;
  bool fit_sample(const TrainingSample& sample) final;
  void fit_finish() final;
  // Every training sample that reached the node, in sample order.
  virtual void fit_all(std::vector<TrainingSample> samples) = 0;

 private:
  std::vector<TrainingSample> samples_;
};

// A source enumerates samples, then produces each one's outputs in process() (random access,
// so samples can be read in parallel).
class SourceNode : public Node {
 public:
  virtual std::vector<SampleInfo> enumerate() = 0;
};

}  // namespace homesight
