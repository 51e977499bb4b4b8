// inspect / plugins: what the registry holds, printed from the node contracts.
#include <iostream>
#include <sstream>

#include "cli.h"
#include "homesight/alias.h"
#include "homesight/json.h"

namespace homesight::cli {

namespace {

Json port_json(const PortSpec& p) {
  return Json{{"name", p.name}, {"type", p.type}, {"optional", p.optional}, {"multiple", p.multiple}, {"doc", p.doc}};
}

Json param_json(const ParamSpec& s) {
  Json j{{"name", s.name}, {"type", s.type_name()}};
  if (!s.default_value.is_null()) j["default"] = s.default_value;
  j["doc"] = s.doc;
  if (!s.unit.empty()) j["unit"] = s.unit;
  if (s.min) j["min"] = *s.min;
  if (s.max) j["max"] = *s.max;
  if (!s.choices.empty()) j["choices"] = s.choices;
  return j;
}

Json node_json(const NodeType& t) {
  const Contract& c = t.contract;
  Json j{{"kind", "node"}, {"type", c.type()}, {"plugin", t.plugin}, {"doc", c.doc()}};
  j["source"] = c.is_source();
  j["trainable"] = c.is_trainable();
  j["cacheable"] = c.is_cacheable();
  j["phase_aware"] = c.is_phase_aware();
  j["concurrency"] = c.concurrency() == Concurrency::Ordered ? "ordered" : "reentrant";
  j["inputs"] = Json::array();
  for (const auto& p : c.inputs()) j["inputs"].push_back(port_json(p));
  j["outputs"] = Json::array();
  for (const auto& p : c.outputs()) j["outputs"].push_back(port_json(p));
  j["params"] = Json::array();
  for (const auto& p : c.params()) j["params"].push_back(param_json(p));
  return j;
}

Json component_json(const ComponentType& c) {
  return Json{{"kind", "component"},      {"type", c.kind + "/" + c.name},
              {"component_kind", c.kind}, {"name", c.name},
              {"plugin", c.plugin},       {"doc", c.doc}};
}

std::string scalar_text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

void print_node(std::ostream& os, const NodeType& t) {
  const Contract& c = t.contract;
  os << c.type() << "  [plugin " << t.plugin << "]";
  std::vector<std::string> flags;
  if (c.is_source()) flags.push_back("source");
  if (c.is_trainable()) flags.push_back("trainable");
  if (c.is_cacheable()) flags.push_back("cacheable");
  if (c.is_phase_aware()) flags.push_back("phase-aware");
  flags.push_back(c.concurrency() == Concurrency::Ordered ? "ordered" : "reentrant");
  os << "  (";
  for (std::size_t i = 0; i < flags.size(); ++i) os << (i ? ", " : "") << flags[i];
  os << ")\n  " << c.doc() << "\n";
  auto ports = [&](const char* title, const std::vector<PortSpec>& ps) {
    if (ps.empty()) return;
    os << "  " << title << ":\n";
    for (const auto& p : ps) {
      os << "    " << p.name << " : " << p.type;
      if (p.optional) os << " (optional)";
      if (p.multiple) os << " (multiple)";
      os << "\n      " << p.doc << "\n";
    }
  };
  ports("inputs", c.inputs());
  ports("outputs", c.outputs());
  if (!c.params().empty()) {
    os << "  parameters:\n";
    for (const auto& p : c.params()) {
      os << "    " << p.name << " : " << p.type_name();
      if (p.required())
        os << " (required)";
      else
        os << " = " << scalar_text(p.default_value);
      if (!p.unit.empty()) os << " [" << p.unit << "]";
      if (p.min || p.max)
        os << " range " << (p.min ? std::to_string(*p.min) : "-inf") << " .. "
           << (p.max ? std::to_string(*p.max) : "inf");
      if (!p.choices.empty()) {
        os << " choices {";
        for (std::size_t i = 0; i < p.choices.size(); ++i) os << (i ? ", " : "") << p.choices[i];
        os << "}";
      }
      os << "\n      " << p.doc << "\n";
    }
  }
}

std::string yaml_scalar(const Json& v) {
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    bool plain = !s.empty() && s.find_first_of(":#{}[],&*!|>'\"%@`") == std::string::npos && s.front() != ' ' &&
                 s.back() != ' ' && s != "true" && s != "false" && s != "null" &&
                 s.find_first_not_of("0123456789.-+e") != std::string::npos;
    return plain ? s : v.dump();
  }
  return v.dump();  // numbers, bools and flow lists are valid YAML as JSON
}

// A ready-to-paste stanza with every default, wired to placeholders.
void print_yaml(std::ostream& os, const NodeType& t) {
  const Contract& c = t.contract;
  std::string name = c.type().substr(c.type().rfind('.') + 1);
  os << "# " << c.doc() << "\n";
  os << name << ":\n  type: " << c.type() << "\n";
  if (!c.params().empty()) {
    os << "  params:\n";
    for (const auto& p : c.params()) {
      os << "    " << p.name << ": " << (p.required() ? "null  # REQUIRED" : yaml_scalar(p.default_value));
      std::string note = p.type_name();
      if (!p.unit.empty()) note += ", " + p.unit;
      if (!p.choices.empty()) {
        note += ", one of";
        for (const auto& ch : p.choices) note += " " + ch;
      }
      os << "  # " << note << ": " << p.doc << "\n";
    }
  }
  if (!c.inputs().empty()) {
    os << "  inputs:\n";
    for (const auto& p : c.inputs())
      os << "    " << p.name << ": " << (p.multiple ? "[node.port]" : "node.port") << "  # " << p.type
         << (p.optional ? " (optional)" : "") << "\n";
  }
}

}  // namespace

int cmd_inspect(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout << "usage: homesight inspect [TYPE] [--json] [--yaml]\n"
                 "Lists every node type and component (or one TYPE) with its plugin, doc, ports and parameters.\n"
                 "  --json  one JSON array of {kind, type, plugin, doc, inputs, outputs, params}\n"
                 "  --yaml  a ready-to-paste node stanza with every default (needs TYPE)\n";
    return kExitOk;
  }
  bool json = args.flag("--json"), yaml = args.flag("--yaml");
  auto pos = args.positional();
  if (pos.size() > 1) throw config_error("homesight inspect takes at most one TYPE");
  Environment env;
  load_environment(env, plugin_dirs);
  const Registry& r = env.registry;
  std::vector<const NodeType*> nodes;
  std::vector<const ComponentType*> comps;
  if (pos.empty()) {
    if (yaml) throw config_error("--yaml needs a node TYPE");
    for (const auto& t : r.node_types()) nodes.push_back(r.find_node(t));
    comps = r.components();
  } else {
    const std::string& want = pos[0];
    if (const NodeType* t = r.find_node(want)) nodes.push_back(t);
    for (const ComponentType* c : r.components())
      if (c->kind + "/" + c->name == want || c->kind == want) comps.push_back(c);
    if (nodes.empty() && comps.empty()) {
      std::vector<std::string> all = r.node_types();
      for (const ComponentType* c : r.components()) all.push_back(c->kind + "/" + c->name);
      throw config_error("unknown node type or component '" + want + "'" + did_you_mean(want, all));
    }
  }
  if (yaml) {
    if (nodes.empty()) throw config_error("--yaml needs a node TYPE, '" + pos[0] + "' is a component");
    print_yaml(std::cout, *nodes[0]);
    return kExitOk;
  }
  if (json) {
    Json out = Json::array();
    for (const NodeType* t : nodes) out.push_back(node_json(*t));
    for (const ComponentType* c : comps) out.push_back(component_json(*c));
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  for (const NodeType* t : nodes) {
    print_node(std::cout, *t);
    std::cout << "\n";
  }
  if (!comps.empty()) {
    std::cout << "components:\n";
    for (const ComponentType* c : comps)
      std::cout << "  " << c->kind << "/" << c->name << "  [plugin " << c->plugin << "]\n      " << c->doc << "\n";
  }
  // Old node type names that still load (homesight/alias.h), in the full listing only.
  if (pos.empty())
    if (const auto aliases = node_aliases(r); !aliases.empty()) {
      std::cout << "deprecated names:\n";
      for (const auto& [from, to] : aliases) std::cout << "  " << from << " -> " << to << "\n";
    }
  return kExitOk;
}

int cmd_plugins(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout << "usage: homesight plugins [--json]\n"
                 "Lists every plugin library found on the search path, loaded or refused (with the reason).\n"
                 "Search path: the build's plugin dir, $HOMESIGHT_PLUGIN_PATH, then --plugin-path DIR.\n";
    return kExitOk;
  }
  bool json = args.flag("--json");
  args.positional();
  Environment env;
  load_environment(env, plugin_dirs);
  if (json) {
    Json out = Json::array();
    for (const auto& p : env.plugins)
      out.push_back(Json{{"file", p.file},
                         {"name", p.name},
                         {"version", p.version},
                         {"build_tag", p.build_tag},
                         {"abi", p.abi_version},
                         {"loaded", p.loaded},
                         {"conflict", p.conflict},
                         {"reason", p.reason}});
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "search path:\n";
  for (const auto& d : plugin_search_path(plugin_dirs)) std::cout << "  " << d << "\n";
  bool bad = false;
  for (const auto& p : env.plugins) {
    if (p.loaded && !p.conflict)
      std::cout << "loaded   " << p.name << " " << p.version << "  " << p.file << "\n";
    else if (p.loaded)
      std::cout << "CONFLICT " << p.name << " " << p.version << "  " << p.file << "\n         " << p.reason << "\n",
          bad = true;
    else
      std::cout << "refused  " << p.file << "\n         " << p.reason << "\n", bad = true;
  }
  if (env.plugins.empty()) std::cout << "(no plugins found)\n";
  return bad ? kExitFailure : kExitOk;
}

}  // namespace homesight::cli
