#include "config/emit.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "config/yaml_tree.h"

namespace homesight::config {

namespace {

// A literal "${" in a resolved value must not be substituted again when the file is reloaded.
std::string escape_vars(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "${") == 0) out += '$';
    out += s[i];
  }
  return out;
}

void emit_string(YAML::Emitter& out, const std::string& raw) {
  const std::string s = escape_vars(raw);
  // Quote what a reader would otherwise take for a number, bool or null ("8", "true", "").
  const Json typed = scalar_to_json(s, false);
  if (!typed.is_string())
    out << YAML::DoubleQuoted << s;
  else
    out << s;
}

bool is_scalar(const Json& j) { return !j.is_array() && !j.is_object(); }

void emit_json(YAML::Emitter& out, const Json& j) {
  if (j.is_null())
    out << YAML::Null;
  else if (j.is_boolean())
    out << (j.get<bool>() ? "true" : "false");
  else if (j.is_number_unsigned())
    out << std::to_string(j.get<unsigned long long>());
  else if (j.is_number_integer())
    out << std::to_string(j.get<long long>());
  else if (j.is_number_float())
    out << format_float(j.get<double>());
  else if (j.is_string())
    emit_string(out, j.get<std::string>());
  else if (j.is_array()) {
    if (std::all_of(j.begin(), j.end(), is_scalar)) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const auto& item : j) emit_json(out, item);
    out << YAML::EndSeq;
  } else {
    if (std::all_of(j.begin(), j.end(), is_scalar)) out << YAML::Flow;
    out << YAML::BeginMap;
    for (const auto& [k, v] : j.items()) {
      out << YAML::Key;
      emit_string(out, k);
      out << YAML::Value;
      emit_json(out, v);
    }
    out << YAML::EndMap;
  }
}

void emit_key(YAML::Emitter& out, const std::string& key) {
  out << YAML::Key;
  emit_string(out, key);
  out << YAML::Value;
}

std::string ref_text(const EdgeRef& r) { return r.node + "." + r.port; }

}  // namespace

std::string emit_resolved(const Graph& g) {
  YAML::Emitter out;
  out << YAML::Comment("resolved from " + g.file + ": includes merged, variables substituted, every parameter set");
  out << YAML::Newline << YAML::BeginMap;
  emit_key(out, "pipeline");
  emit_string(out, g.name);
  if (!g.doc.empty()) {
    emit_key(out, "doc");
    emit_string(out, g.doc);
  }
  if (!g.vars.empty()) {
    emit_key(out, "vars");
    // Straight from the map, as emit_json would write it: building an ordered_json object first
    // made 100,000 vars cost 16 s (each insertion scans the object).
    out << YAML::Flow << YAML::BeginMap;
    for (const auto& [k, v] : g.vars) {
      emit_key(out, k);
      emit_string(out, v);
    }
    out << YAML::EndMap;
  }

  emit_key(out, "sources");
  out << YAML::BeginMap;
  for (const SourceConfig& s : g.sources) {
    emit_key(out, s.name);
    out << YAML::BeginMap;
    emit_key(out, "type");
    emit_string(out, s.type);
    emit_key(out, "params");
    emit_json(out, s.params);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;

  emit_key(out, "nodes");
  out << YAML::BeginMap;
  for (const NodeConfig& n : g.nodes) {
    emit_key(out, n.name);
    out << YAML::BeginMap;
    emit_key(out, "type");
    emit_string(out, n.type);
    emit_key(out, "params");
    emit_json(out, n.params);
    if (!n.inputs.empty()) {
      emit_key(out, "inputs");
      Json inputs = Json::object();
      for (const InputBinding& b : n.inputs) {
        const PortSpec* port = n.node_type ? n.node_type->contract.find_input(b.port) : nullptr;
        if (port && port->multiple) {
          Json list = Json::array();
          for (const EdgeRef& r : b.from) list.push_back(ref_text(r));
          inputs[b.port] = list;
        } else if (!b.from.empty()) {
          inputs[b.port] = ref_text(b.from.front());
        }
      }
      emit_json(out, inputs);
    }
    if (n.cache >= 0) {
      emit_key(out, "cache");
      out << (n.cache ? "true" : "false");
    }
    if (n.fit_every != 1) {
      emit_key(out, "fit_every");
      out << std::to_string(n.fit_every);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;

  emit_key(out, "settings");
  out << YAML::BeginMap;
  emit_key(out, "on_error");
  out << (g.settings.on_error == OnError::Skip ? "skip" : "abort");
  emit_key(out, "threads");
  out << std::to_string(g.settings.threads);
  emit_key(out, "run_source");
  emit_string(out, g.settings.run_source);
  if (g.find_source(g.settings.fit_source)) {  // the default "train" need not exist when nothing trains
    emit_key(out, "fit_source");
    emit_string(out, g.settings.fit_source);
  }
  out << YAML::EndMap;

  out << YAML::EndMap;
  if (!out.good()) throw internal_error("cannot write the resolved config: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace homesight::config
