// resolve_params: fill defaults into a node's parameters and check each against its contract.
#include <cmath>

#include "config/param_check.h"
#include "config/yaml_tree.h"
#include "homesight/runtime/graph.h"

namespace homesight::config {

namespace {

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string range_text(const ParamSpec& p) {
  if (p.min && p.max) return "in [" + format_number(*p.min) + ", " + format_number(*p.max) + "]";
  if (p.min) return ">= " + format_number(*p.min);
  return "<= " + format_number(*p.max);
}

bool in_range(const ParamSpec& p, double v) {
  if (p.min && !(v >= *p.min)) return false;
  if (p.max && !(v <= *p.max)) return false;
  return true;
}

// Strings, enums and components accept any scalar, as its text.
bool scalar_text(const Json& v, std::string& out) {
  if (v.is_string())
    out = v.get<std::string>();
  else if (v.is_number_float())
    out = format_float(v.get<double>());
  else if (v.is_number() || v.is_boolean())
    out = v.dump();
  else
    return false;
  return true;
}

// Checks one given value; returns false (with `error` set) when it does not fit the spec.
bool check_value(const ParamSpec& p, const Json& v, const std::string& node_type, const Registry& registry, Json& out,
                 std::string& error) {
  const std::string what = "parameter '" + p.name + "' of " + node_type;
  auto wrong_type = [&] {
    error = what + " expects " + p.type_name() + ", got " + describe_json(v);
    return false;
  };
  switch (p.type) {
    case ParamType::Int:
      if (!v.is_number_integer()) return wrong_type();
      if (!in_range(p, v.get<double>())) {
        error = what + " must be " + range_text(p) + ", got " + v.dump();
        return false;
      }
      out = v;
      return true;
    case ParamType::Float:
      if (!v.is_number()) return wrong_type();
      if (!in_range(p, v.get<double>())) {
        error = what + " must be " + range_text(p) + ", got " + format_number(v.get<double>());
        return false;
      }
      out = v.get<double>();
      return true;
    case ParamType::Bool:
      if (!v.is_boolean()) return wrong_type();
      out = v;
      return true;
    case ParamType::String: {
      std::string s;
      if (!scalar_text(v, s)) return wrong_type();
      out = s;
      return true;
    }
    case ParamType::Enum: {
      std::string s;
      if (!scalar_text(v, s)) return wrong_type();
      for (const auto& c : p.choices)
        if (c == s) {
          out = s;
          return true;
        }
      error = what + " must be one of " + join(p.choices) + "; got " + Json(s).dump() + did_you_mean(s, p.choices);
      return false;
    }
    case ParamType::Component: {
      std::string s;
      if (!scalar_text(v, s)) return wrong_type();
      if (registry.find_component(p.component_kind, s)) {
        out = s;
        return true;
      }
      auto names = registry.component_names(p.component_kind);
      error = what + ": no " + p.component_kind + " component named " + Json(s).dump() + did_you_mean(s, names) +
              (names.empty() ? "; none of that kind is registered (is its plugin loaded?)"
                             : "; registered: " + join(names));
      return false;
    }
    case ParamType::List:
      if (!v.is_array()) return wrong_type();
      if (p.min || p.max)
        for (std::size_t i = 0; i < v.size(); ++i)
          if (v[i].is_number() && !in_range(p, v[i].get<double>())) {
            error = what + ": item " + std::to_string(i + 1) + " must be " + range_text(p) + ", got " +
                    format_number(v[i].get<double>());
            return false;
          }
      out = v;
      return true;
  }
  return wrong_type();
}

}  // namespace

Json check_params(const Contract& contract, const Json& given, const Registry& registry, const std::string& who,
                  const std::map<std::string, ParamSite>& sites, const SourceLocation& block,
                  std::vector<Diagnostic>& diagnostics) {
  auto site = [&](const std::string& name, bool key) {
    auto it = sites.find(name);
    if (it != sites.end()) {
      const SourceLocation& l = key ? it->second.key : it->second.value;
      if (!l.file.empty()) return l;
    }
    auto blk = sites.find("");
    if (blk != sites.end() && !blk->second.key.file.empty()) return blk->second.key;
    return block;
  };
  const std::string owner = (who.empty() ? contract.type() : who + " (" + contract.type() + ")");

  Json out = Json::object();
  if (!given.is_null() && !given.is_object()) {
    diagnostics.push_back(
        {site("", false), owner + ": parameters must be a map of name: value, got " + describe_json(given)});
  }
  const Json& values = given.is_object() ? given : Json::object();

  for (const auto& [name, value] : values.items()) {
    if (contract.find_param(name)) continue;
    std::string msg = owner + " has no parameter '" + name + "'";
    const auto names = contract.param_names();
    std::string hint = did_you_mean(name, names);
    if (!hint.empty())
      msg += hint;
    else if (names.empty())
      msg += "; it takes no parameters";
    else if (names.size() <= 8)
      msg += "; its parameters are: " + join(names);
    diagnostics.push_back({site(name, true), msg});
  }

  for (const ParamSpec& p : contract.params()) {
    auto it = values.find(p.name);
    if (it == values.end() || it->is_null()) {  // a null value means "not given"
      if (p.required())
        diagnostics.push_back({block, owner + ": missing required parameter '" + p.name + "' (" + p.type_name() + ")"});
      else
        out[p.name] = p.type == ParamType::Float && p.default_value.is_number() ? Json(p.default_value.get<double>())
                                                                                : p.default_value;
      continue;
    }
    Json checked;
    std::string error;
    if (check_value(p, *it, contract.type(), registry, checked, error))
      out[p.name] = std::move(checked);
    else
      diagnostics.push_back({site(p.name, false), error});
  }
  return out;
}

}  // namespace homesight::config

namespace homesight {

Json resolve_params(const Contract& contract, const Json& given, const Registry& registry, const std::string& node_name,
                    const std::map<std::string, SourceLocation>& locations, const SourceLocation& block_location,
                    std::vector<Diagnostic>& diagnostics) {
  std::map<std::string, config::ParamSite> sites;
  for (const auto& [name, loc] : locations) sites[name] = {loc, loc};
  const std::string who = node_name.empty() || node_name == contract.type() ? "" : "node '" + node_name + "'";
  return config::check_params(contract, given, registry, who, sites, block_location, diagnostics);
}

}  // namespace homesight
