#include "homesight/contract.h"

namespace homesight {

std::string param_type_name(ParamType t, const std::string& component_kind) {
  switch (t) {
    case ParamType::Int:
      return "int";
    case ParamType::Float:
      return "float";
    case ParamType::Bool:
      return "bool";
    case ParamType::String:
      return "string";
    case ParamType::Enum:
      return "enum";
    case ParamType::List:
      return "list";
    case ParamType::Component:
      return "component:" + component_kind;
  }
  return "string";
}

PortBuilder Contract::input(std::string name, std::string type, std::string doc) {
  inputs_.push_back(PortSpec{std::move(name), std::move(type), std::move(doc)});
  return PortBuilder(inputs_.back());
}
PortBuilder Contract::output(std::string name, std::string type, std::string doc) {
  outputs_.push_back(PortSpec{std::move(name), std::move(type), std::move(doc)});
  return PortBuilder(outputs_.back());
}

ParamSpec& Contract::add_param(std::string name, ParamType type, Json def, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.default_value = std::move(def);
  s.doc = std::move(doc);
  params_.push_back(std::move(s));
  return params_.back();
}

ParamBuilder Contract::param_int(std::string name, long long def, std::string doc) {
  return ParamBuilder(add_param(std::move(name), ParamType::Int, def, std::move(doc)));
}
ParamBuilder Contract::param_float(std::string name, double def, std::string doc) {
  return ParamBuilder(add_param(std::move(name), ParamType::Float, def, std::move(doc)));
}
ParamBuilder Contract::param_bool(std::string name, bool def, std::string doc) {
  return ParamBuilder(add_param(std::move(name), ParamType::Bool, def, std::move(doc)));
}
ParamBuilder Contract::param_string(std::string name, std::string def, std::string doc) {
  return ParamBuilder(add_param(std::move(name), ParamType::String, std::move(def), std::move(doc)));
}
ParamBuilder Contract::param_enum(std::string name, std::string def, std::vector<std::string> choices,
                                  std::string doc) {
  auto& s = add_param(std::move(name), ParamType::Enum, std::move(def), std::move(doc));
  s.choices = std::move(choices);
  return ParamBuilder(s);
}
ParamBuilder Contract::param_list(std::string name, Json def, std::string doc) {
  if (def.is_null()) def = Json::array();
  return ParamBuilder(add_param(std::move(name), ParamType::List, std::move(def), std::move(doc)));
}
ParamBuilder Contract::param_component(std::string name, std::string kind, std::string def, std::string doc) {
  auto& s = add_param(std::move(name), ParamType::Component, std::move(def), std::move(doc));
  s.component_kind = std::move(kind);
  return ParamBuilder(s);
}
ParamBuilder Contract::param_required(std::string name, ParamType type, std::string doc) {
  return ParamBuilder(add_param(std::move(name), type, nullptr, std::move(doc)));
}

template <class Vec>
static auto find_named(const Vec& v, const std::string& n) -> decltype(&v.front()) {
  for (const auto& x : v)
    if (x.name == n) return &x;
  return nullptr;
}
template <class Vec>
static std::vector<std::string> names_of(const Vec& v) {
  std::vector<std::string> out;
  for (const auto& x : v) out.push_back(x.name);
  return out;
}

const PortSpec* Contract::find_input(const std::string& n) const { return find_named(inputs_, n); }
const PortSpec* Contract::find_output(const std::string& n) const { return find_named(outputs_, n); }
const ParamSpec* Contract::find_param(const std::string& n) const { return find_named(params_, n); }
std::vector<std::string> Contract::input_names() const { return names_of(inputs_); }
std::vector<std::string> Contract::output_names() const { return names_of(outputs_); }
std::vector<std::string> Contract::param_names() const { return names_of(params_); }

}  // namespace homesight
