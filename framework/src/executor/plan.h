#pragma once
// The executor's view of a pipeline: one live instance per node and per source, and for each
// pass (a fit pass for some trainable nodes, or the run) a plan saying which units run, where
// each input comes from, which outputs may be cached and under which key.
#include <memory>
#include <string>
#include <vector>

#include "executor/hash.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"

namespace homesight::exec {

// What one worker measured for one instance.
struct UnitStats {
  std::size_t calls = 0, cache_hits = 0;
  std::vector<float> durations_ms;  // one per process() call, for the p95
};

// A node or source instance living for the whole run.
struct Instance {
  std::size_t id = 0;  // index into the per-worker stats
  std::string name, type;
  bool is_source = false;
  const Contract* contract = nullptr;
  const NodeConfig* config = nullptr;  // nodes only
  std::shared_ptr<Node> node;
  SourceNode* source = nullptr;            // sources only
  std::string artifact_dir;                // <run>/artifacts/<name>
  Hash128 base_key;                        // type, plugin, plugin version, resolved parameters
  std::vector<const TypeOps*> output_ops;  // per output port (null: unknown type)
  bool serializable = false;               // every output type can be written to and read from the cache
  bool ordered = false;
  bool wants_cache = false;  // contract or `cache: 1`, and not `cache: 0`

  // Sources: the enumerated samples and a hash of each one's id, identity and meta.
  bool enumerated = false;
  std::vector<SampleInfo> samples;
  std::vector<Hash128> sample_hashes;

  // Trainable nodes.
  bool trained = false;
  Hash128 state_key;
  std::string state_origin;  // "fit" or "cache"
  Json fit_report;           // Node::fit_report(), kept with the cached state
  double fit_ms = 0;
};

// An input edge: output `port` of unit `unit` (0 = the pass's source).
struct Edge {
  std::size_t unit = 0;
  std::size_t port = 0;
};

struct UnitPlan {
  Instance* inst = nullptr;
  std::vector<std::vector<Edge>> inputs;  // per contract input port
  bool needed = false;                    // evaluated in this pass
  bool cacheable = false;
  bool after_ordered = false;                 // something upstream is ordered
  Hash128 static_key;                         // everything but the sample
  int gate = -1;                              // index of its OrderGate, for ordered units
  std::vector<std::size_t> required_outputs;  // output ports some needed unit must receive
};

struct PhasePlan {
  std::string label;               // "run" or "fit <node>[, <node>...]"
  std::vector<UnitPlan> units;     // [0] = source, [1 + k] = graph.nodes[k]
  std::vector<std::size_t> roots;  // evaluated per sample, in this order
  std::size_t gates = 0;
  // Fit passes: the units being fitted, in graph order (none of them upstream of another); each
  // sample's inputs to each of them are collected in one pass over the fit source.
  std::vector<std::size_t> fit_targets;
  bool is_fit() const { return !fit_targets.empty(); }
};

// Parameters as canonical JSON (keys sorted at every level), so the key ignores YAML order.
std::string canonical_json(const Json& j);

// Instance key from type, plugin, plugin version and parameters.
Hash128 base_key(const std::string& type, const NodeType& nt, const Json& params,
                 const std::vector<PluginRecord>& plugins);

// Fills output_ops / serializable / ordered / wants_cache from the registry.
void describe_outputs(Instance& inst, const Registry& registry, int cache_setting);

// Builds the plan for the run (`fit_targets` empty) or for fitting the graph nodes `fit_targets`
// (indices into graph.nodes) together. `nodes[k]` is the instance of graph.nodes[k]; `source`
// the pass's source.
// `extra_roots` (unit indices: 0 = the source, 1 + k = graph.nodes[k]) are evaluated on every
// sample of the run too (tapped ports).
PhasePlan build_plan(const Graph& graph, std::vector<Instance>& nodes, Instance& source,
                     const std::vector<std::size_t>& fit_targets, const std::vector<std::size_t>& extra_roots,
                     bool use_cache);

// Hash of every sample of a source (what a fit over it saw).
Hash128 source_identity(const Instance& source, const Hash128& source_key);

}  // namespace homesight::exec
