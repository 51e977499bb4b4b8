#pragma once
// A node's contract: the one static declaration of its ports, parameters and behaviour.
// Validation, `homesight inspect`, `--set`, YAML skeletons and docs are all generated from it.
#include <optional>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/value.h"

namespace homesight {

struct PortSpec {
  std::string name;
  std::string type;  // stable type name, e.g. "Histograms"
  std::string doc;
  bool optional = false;  // an input that may be left unconnected
  bool multiple = false;  // an input that takes a list of upstream ports
};

enum class ParamType { Int, Float, Bool, String, Enum, List, Component };
// "int", "float", "bool", "string", "enum", "list", "component:<kind>"
std::string param_type_name(ParamType t, const std::string& component_kind = "");

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::String;
  Json default_value;  // null = required (no default)
  std::string doc;
  std::string unit;
  std::optional<double> min, max;
  std::vector<std::string> choices;  // Enum
  std::string component_kind;        // Component
  bool required() const { return default_value.is_null(); }
  std::string type_name() const { return param_type_name(type, component_kind); }
};

enum class Concurrency {
  Reentrant,  // process() may run for several samples at once: keep it free of mutable state
  Ordered     // process() sees one sample at a time, in sample order (e.g. multi-view fusion)
};

class Contract;

// Fluent refinements of a just-declared parameter.
class ParamBuilder {
 public:
  explicit ParamBuilder(ParamSpec& s) : spec_(s) {}
  ParamBuilder& range(double lo, double hi) {
    spec_.min = lo;
    spec_.max = hi;
    return *this;
  }
  ParamBuilder& min(double lo) {
    spec_.min = lo;
    return *this;
  }
  ParamBuilder& max(double hi) {
    spec_.max = hi;
    return *this;
  }
  ParamBuilder& unit(std::string u) {
    spec_.unit = std::move(u);
    return *this;
  }

 private:
  ParamSpec& spec_;
};

class PortBuilder {
 public:
  explicit PortBuilder(PortSpec& s) : spec_(s) {}
  PortBuilder& optional() {
    spec_.optional = true;
    return *this;
  }
  PortBuilder& multiple() {
    spec_.multiple = true;
    return *this;
  }

 private:
  PortSpec& spec_;
};

class Contract {
 public:
  Contract& doc(std::string d) {
    doc_ = std::move(d);
    return *this;
  }

  template <class T>
  PortBuilder input(std::string name, std::string doc) {
    return input(std::move(name), TypeName<T>::value, std::move(doc));
  }
  template <class T>
  PortBuilder output(std::string name, std::string doc) {
    return output(std::move(name), TypeName<T>::value, std::move(doc));
  }
  PortBuilder input(std::string name, std::string type, std::string doc);
  PortBuilder output(std::string name, std::string type, std::string doc);

  // Typed parameters. T is one of int, double, bool, std::string.
  ParamBuilder param_int(std::string name, long long def, std::string doc);
  ParamBuilder param_float(std::string name, double def, std::string doc);
  ParamBuilder param_bool(std::string name, bool def, std::string doc);
  ParamBuilder param_string(std::string name, std::string def, std::string doc);
  ParamBuilder param_enum(std::string name, std::string def, std::vector<std::string> choices, std::string doc);
  // A list; its items may be scalars or nested maps (e.g. a fusion tree).
  ParamBuilder param_list(std::string name, Json def, std::string doc);
  // A named component of `kind` (e.g. "metric"), validated against the registry.
  ParamBuilder param_component(std::string name, std::string kind, std::string def, std::string doc);
  // A parameter the user must set (no default).
  ParamBuilder param_required(std::string name, ParamType type, std::string doc);

  Contract& trainable() {
    trainable_ = true;
    return *this;
  }
  Contract& ordered() {
    concurrency_ = Concurrency::Ordered;
    return *this;
  }
  // Outputs may be cached on disk keyed by parameters and inputs (worth it for costly nodes;
  // every output type must be serializable).
  Contract& cacheable() {
    cacheable_ = true;
    return *this;
  }
  // process() reads ProcessContext::fitting(): its outputs, and everything downstream, are keyed
  // by the pass (fit or run), so a run never reads what a fit pass made.
  Contract& phase_aware() {
    phase_aware_ = true;
    return *this;
  }

  // --- read side
  const std::string& type() const { return type_; }
  const std::string& doc() const { return doc_; }
  const std::vector<PortSpec>& inputs() const { return inputs_; }
  const std::vector<PortSpec>& outputs() const { return outputs_; }
  const std::vector<ParamSpec>& params() const { return params_; }
  bool is_trainable() const { return trainable_; }
  bool is_cacheable() const { return cacheable_; }
  bool is_source() const { return source_; }
  bool is_phase_aware() const { return phase_aware_; }
  Concurrency concurrency() const { return concurrency_; }
  const PortSpec* find_input(const std::string& n) const;
  const PortSpec* find_output(const std::string& n) const;
  const ParamSpec* find_param(const std::string& n) const;
  std::vector<std::string> input_names() const;
  std::vector<std::string> output_names() const;
  std::vector<std::string> param_names() const;

  // Set by the registry.
  void set_type(std::string t) { type_ = std::move(t); }
  void set_source() { source_ = true; }

 private:
  ParamSpec& add_param(std::string name, ParamType type, Json def, std::string doc);

  std::string type_, doc_;
  std::vector<PortSpec> inputs_, outputs_;
  std::vector<ParamSpec> params_;
  bool trainable_ = false, cacheable_ = false, source_ = false, phase_aware_ = false;
  Concurrency concurrency_ = Concurrency::Reentrant;
};

}  // namespace homesight
