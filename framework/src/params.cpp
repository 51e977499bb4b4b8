#include "homesight/params.h"

#include "homesight/contract.h"
#include "homesight/registry.h"

namespace homesight {

Component::~Component() = default;

const Json& Params::json(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw internal_error("node asked for parameter '" + name + "' that its contract does not declare")
        .node(node_)
        .param(name);
  return *it;
}

bool Params::has(const std::string& name) const { return values_.contains(name) && !values_[name].is_null(); }

template <class F>
static auto typed(const Params& p, const std::string& name, const char* want, F&& f) {
  const Json& j = p.json(name);
  try {
    return f(j);
  } catch (const Json::exception&) {
    throw internal_error("parameter '" + name + "' is not a " + want).node(p.node()).param(name);
  }
}

long long Params::integer(const std::string& name) const {
  return typed(*this, name, "int", [](const Json& j) {
    if (!j.is_number_integer()) throw Json::type_error::create(302, "int", nullptr);
    return j.get<long long>();
  });
}
double Params::number(const std::string& name) const {
  return typed(*this, name, "number", [](const Json& j) {
    if (!j.is_number()) throw Json::type_error::create(302, "number", nullptr);
    return j.get<double>();
  });
}
bool Params::flag(const std::string& name) const {
  return typed(*this, name, "bool", [](const Json& j) { return j.get<bool>(); });
}
std::string Params::string(const std::string& name) const {
  return typed(*this, name, "string", [](const Json& j) { return j.get<std::string>(); });
}
std::vector<double> Params::numbers(const std::string& name) const {
  return typed(*this, name, "list of numbers", [](const Json& j) { return j.get<std::vector<double>>(); });
}
std::vector<std::string> Params::strings(const std::string& name) const {
  return typed(*this, name, "list of strings", [](const Json& j) { return j.get<std::vector<std::string>>(); });
}

std::shared_ptr<Component> Params::make_component(const std::string& name) const {
  if (!registry_) throw internal_error("component parameter '" + name + "' without a registry").node(node_).param(name);
  const std::string chosen = string(name);
  std::string kind;
  if (contract_) {
    const ParamSpec* spec = contract_->find_param(name);
    if (!spec || spec->type != ParamType::Component)
      throw internal_error("parameter '" + name + "' is not a component parameter").node(node_).param(name);
    kind = spec->component_kind;
  } else {
    for (const ComponentType* c : registry_->components()) {
      if (c->name != chosen) continue;
      if (!kind.empty() && kind != c->kind)
        throw internal_error("component '" + chosen + "' exists in kinds '" + kind + "' and '" + c->kind +
                             "': give Params its contract")
            .node(node_)
            .param(name);
      kind = c->kind;
    }
  }
  if (!registry_->find_component(kind, chosen))
    throw config_error("no component '" + chosen + "' of kind '" + kind + "'" +
                       did_you_mean(chosen, registry_->component_names(kind)))
        .node(node_)
        .param(name);
  return registry_->create_component(kind, chosen);
}

Error Params::bad_component(const std::string& name) const {
  return internal_error("component chosen by parameter '" + name +
                        "' does not implement the interface the node expects")
      .node(node_)
      .param(name);
}

}  // namespace homesight
