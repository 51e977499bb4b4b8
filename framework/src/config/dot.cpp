// `homesight graph`: the pipeline as Graphviz DOT. The named sources feed one "source" node
// (the current source: the fit source while fitting, the run source while running); edges
// carry the port type; node labels show the type and every non-default parameter.
#include <sstream>

#include "config/yaml_tree.h"
#include "homesight/runtime/graph.h"

namespace homesight {

namespace {

std::string dot_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string value_text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return config::format_float(v.get<double>());
  return v.dump();
}

// "type\nname=value..." for the parameters that differ from the contract's defaults.
std::string label(const std::string& name, const std::string& type, const NodeType* t, const Json& params) {
  std::string l = name + "\n" + type;
  if (!t) return l;
  for (const ParamSpec& p : t->contract.params()) {
    auto it = params.find(p.name);
    if (it == params.end() || *it == p.default_value) continue;
    l += "\n" + p.name + "=" + value_text(*it);
  }
  if (t->contract.is_trainable()) l += "\n[trainable]";
  return l;
}

}  // namespace

std::string to_dot(const Graph& g) {
  std::ostringstream os;
  os << "digraph " << dot_string(g.name) << " {\n";
  os << "  rankdir=LR;\n";
  os << "  node [shape=box, fontname=\"Helvetica\", fontsize=10];\n";
  os << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  os << "  " << dot_string(kSourceRef) << " [shape=point, width=0.15, xlabel=\"source\"];\n";
  for (const SourceConfig& s : g.sources) {
    os << "  " << dot_string(s.name)
       << " [shape=ellipse, label=" << dot_string(label(s.name, s.type, s.node_type, s.params)) << "];\n";
    std::string role;
    if (s.name == g.settings.run_source) role = "run";
    if (s.name == g.settings.fit_source && g.has_trainable()) role += role.empty() ? "fit" : "+fit";
    os << "  " << dot_string(s.name) << " -> " << dot_string(kSourceRef) << " [style=dashed"
       << (role.empty() ? "" : ", label=" + dot_string(role)) << "];\n";
  }
  for (const NodeConfig& n : g.nodes) {
    os << "  " << dot_string(n.name) << " [label=" << dot_string(label(n.name, n.type, n.node_type, n.params))
       << (n.node_type && n.node_type->contract.is_trainable() ? ", peripheries=2" : "") << "];\n";
  }
  for (const NodeConfig& n : g.nodes) {
    for (const InputBinding& b : n.inputs) {
      const PortSpec* in = n.node_type ? n.node_type->contract.find_input(b.port) : nullptr;
      for (const EdgeRef& r : b.from) {
        os << "  " << dot_string(r.node) << " -> " << dot_string(n.name)
           << " [label=" << dot_string(in ? in->type : "?")
           << ", tooltip=" << dot_string(r.node + "." + r.port + " -> " + n.name + "." + b.port) << "];\n";
      }
    }
  }
  os << "}\n";
  return os.str();
}

}  // namespace homesight
