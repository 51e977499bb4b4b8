#pragma once
// A pipeline after parse → resolve → validate → plan: every node's type is known, parameters
// are complete and type-checked, edges are resolved and type-matched, nodes are in dependency
// order. Nothing here depends on yaml-cpp.
#include <map>
#include <string>
#include <vector>

#include "homesight/error.h"
#include "homesight/json.h"
#include "homesight/registry.h"

namespace homesight {

// The name wiring uses for "the current source" (train source while fitting, test source while
// running): `inputs: {frame: source.frame}`.
inline constexpr const char* kSourceRef = "source";

struct EdgeRef {
  std::string node;  // upstream node name, or kSourceRef
  std::string port;  // upstream output port
  SourceLocation location;
};

struct InputBinding {
  std::string port;  // this node's input port
  std::vector<EdgeRef> from;
  SourceLocation location;
};

enum class OnError { Skip, Abort };

struct NodeConfig {
  std::string name;
  std::string type;
  const NodeType* node_type = nullptr;
  Json params = Json::object();              // resolved: every contract parameter, defaults filled in
  std::vector<std::string> explicit_params;  // those set in YAML or by --set (for `graph`)
  std::map<std::string, SourceLocation> param_locations;
  std::vector<InputBinding> inputs;  // in contract order, connected ports only
  int cache = -1;                    // -1 = contract default, 0 = off, 1 = on
  int fit_every = 1;                 // trainable nodes: fit on every N-th sample of the fit source
  SourceLocation location;           // of the node's key
};

struct SourceConfig {
  std::string name;  // "train", "test", ...
  std::string type;
  const NodeType* node_type = nullptr;
  Json params = Json::object();
  std::vector<std::string> explicit_params;
  SourceLocation location;
};

// At most this many threads run samples (settings.threads, --threads): more only costs memory,
// and asking the OS for 100,000 ended the process ("terminate called ...").
inline constexpr int kMaxThreads = 256;

struct Settings {
  OnError on_error = OnError::Skip;
  int threads = 1;
  std::string run_source = "test";   // the source the run phase streams
  std::string fit_source = "train";  // the source fit phases stream
};

struct Graph {
  std::string name;  // pipeline name (file stem unless `pipeline:` says otherwise)
  std::string file;  // the main YAML file
  std::string doc;
  std::map<std::string, std::string> vars;  // after --var
  std::vector<SourceConfig> sources;
  std::vector<NodeConfig> nodes;  // topological order
  Settings settings;
  std::string resolved_yaml;  // the whole resolved config, for config.resolved.yaml

  const NodeConfig* find_node(const std::string& name) const;
  const SourceConfig* find_source(const std::string& name) const;
  bool has_trainable() const;
};

struct LoadOptions {
  std::vector<std::string> sets;  // "node.param=value" (value is YAML)
  std::vector<std::string> vars;  // "name=value"
};

// Parse, resolve, validate and plan. Throws ConfigErrors with every diagnostic found.
Graph load_graph(const std::string& path, const Registry& registry, const LoadOptions& options = {});
// The same from YAML text (for tests and the fuzzer); `path` names it in diagnostics and is
// the base for relative includes.
Graph load_graph_text(const std::string& text, const std::string& path, const Registry& registry,
                      const LoadOptions& options = {});

// Graphviz DOT: port types on edges, non-default parameters on nodes.
std::string to_dot(const Graph& g);

}  // namespace homesight

namespace homesight {

// Fill defaults into `given` (a JSON object of parameter values) and check each against the
// contract: unknown names (with did-you-mean), types, ranges, choices, component names.
// Findings go to `diagnostics`, located by `locations` (param name → where it was written;
// "" → where the params block is). Used by load_graph and by NodeHarness.
Json resolve_params(const Contract& contract, const Json& given, const Registry& registry, const std::string& node_name,
                    const std::map<std::string, SourceLocation>& locations, const SourceLocation& block_location,
                    std::vector<Diagnostic>& diagnostics);

// Parse YAML text to JSON (scalars typed as YAML 1.2 core: ints, floats, bools, null, strings).
// Throws ConfigErrors (with the location) on a syntax error.
Json yaml_to_json(const std::string& text, const std::string& file = "<text>");

}  // namespace homesight
