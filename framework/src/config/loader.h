#pragma once
// The pipeline loader: parse (files and includes) → resolve (vars, merge, --set) → validate →
// plan. One Loader per load; it collects every diagnostic and throws them together at the end.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "config/vars.h"
#include "config/yaml_tree.h"
#include "homesight/runtime/graph.h"

namespace homesight::config {

struct FileDoc {
  std::string path;  // as shown in diagnostics (relative paths stay relative)
  std::string dir;   // absolute directory: ${here}, and the base of its includes
  YNode root;
  bool main = false;
  bool shape_ok = true;  // false: not a map at all (reported; no follow-up errors about it)
};

// One connection as written: this node's input port ← an upstream port.
struct Wire {
  std::string input;
  EdgeRef from;
};

// A node or source stanza as written (after vars and --set), before validation.
struct Stanza {
  std::string name;
  SourceLocation loc;  // of its key
  YNode body;
};

class Loader {
 public:
  Loader(const Registry& registry, const LoadOptions& options);
  Graph load(const std::string& text, const std::string& path);

 private:
  // --- parse (loader.cpp)
  void load_file(const std::string& text, const std::string& path, const std::string& canonical,
                 std::vector<std::string>& stack, std::vector<std::string>& shown_stack);
  void check_top_level(const FileDoc& f);
  // --- resolve (loader.cpp)
  void define_vars();
  void collect();
  void collect_stanzas(const FileDoc& f, const char* section, std::vector<Stanza>& out);
  void apply_sets();
  void drop_follow_ups(std::size_t validation_start);
  // --- validate and plan (validate.cpp)
  void validate(Graph& g);
  bool check_name(const Stanza& s, const char* what);
  void check_keys(const Stanza& s, const char* what, const std::vector<std::string>& valid);
  const NodeType* check_type(const Stanza& s, bool want_source);
  Json check_stanza_params(const Stanza& s, const char* what, const NodeType& t,
                           std::map<std::string, SourceLocation>& locations, std::vector<std::string>& explicit_params);
  void check_inputs(const Stanza& s, NodeConfig& n, std::vector<Wire>& wires);
  void check_wiring(const Graph& g, const std::vector<std::vector<Wire>>& wires);
  void check_source_ref(const Graph& g, const std::string& where, const PortSpec* in, const EdgeRef& r);
  void check_settings(Graph& g);
  void order(Graph& g, std::vector<NodeConfig> nodes, const std::vector<std::vector<Wire>>& wires);
  void error(const SourceLocation& at, std::string message) { diags_.push_back({at, std::move(message)}); }

  const Registry& registry_;
  const LoadOptions& options_;
  std::vector<FileDoc> files_;     // discovery order; [0] is the main file
  std::vector<std::size_t> post_;  // merge order: every include before its includer
  std::vector<std::string> file_dirs_;
  std::string pipeline_dir_, cwd_;
  Vars vars_;          // every variable, for the pipeline's scalars
  Vars include_vars_;  // built-ins and --var only: include paths are resolved before any vars: is read
  std::string name_, doc_;
  SourceLocation name_loc_;
  std::map<std::string, std::string> resolved_vars_;
  std::vector<Stanza> sources_, nodes_;
  std::map<std::string, std::pair<SourceLocation, YNode>> settings_;  // key → (key loc, value)
  std::vector<Diagnostic> diags_;
  YamlBudget yaml_budget_;  // shared by every file and --set value of this load
  std::size_t files_read_ = 0;
};

// A pipeline file or an included one: a regular file (not a directory, FIFO or device: an
// `include: /dev/zero` read 2.2 GB) of at most this size, and at most this many files per
// pipeline (an include counts each time it is included).
inline constexpr std::uintmax_t kMaxPipelineFileBytes = std::uintmax_t(16) << 20;
inline constexpr std::size_t kMaxPipelineFiles = 1000;
// Why `path` cannot be read as pipeline text ("" when it was read into `out`).
std::string read_pipeline_file(const std::string& path, std::string& out);

}  // namespace homesight::config
