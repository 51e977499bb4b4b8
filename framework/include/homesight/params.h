#pragma once
#include <memory>
#include <string>
#include <vector>

#include "homesight/component.h"
#include "homesight/error.h"
#include "homesight/json.h"

namespace homesight {

class Registry;

// A node's resolved parameters: every declared parameter is present (defaults filled in) and
// has been type-checked against the contract before the node is constructed.
class Params {
 public:
  Params() = default;
  // `contract` tells component parameters their kind; without it the name is looked up in
  // every kind (and must be unambiguous).
  Params(std::string node, Json values, const Registry* registry, const class Contract* contract = nullptr)
      : node_(std::move(node)), values_(std::move(values)), registry_(registry), contract_(contract) {}

  long long integer(const std::string& name) const;
  double number(const std::string& name) const;  // int or float parameters
  bool flag(const std::string& name) const;
  std::string string(const std::string& name) const;                // string and enum parameters
  std::vector<double> numbers(const std::string& name) const;       // list of numbers
  std::vector<std::string> strings(const std::string& name) const;  // list of strings
  const Json& json(const std::string& name) const;
  bool has(const std::string& name) const;

  // Instantiate the component a parameter names, as the interface the node expects.
  template <class C>
  std::shared_ptr<C> component(const std::string& name) const {
    auto c = std::dynamic_pointer_cast<C>(make_component(name));
    if (!c) throw bad_component(name);
    return c;
  }

  const std::string& node() const { return node_; }
  const Json& all() const { return values_; }

 private:
  std::shared_ptr<Component> make_component(const std::string& name) const;
  Error bad_component(const std::string& name) const;

  std::string node_;
  Json values_ = Json::object();
  const Registry* registry_ = nullptr;
  const class Contract* contract_ = nullptr;
};

}  // namespace homesight
