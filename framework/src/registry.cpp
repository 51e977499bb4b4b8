#include "homesight/registry.h"

#include <iostream>
#include <mutex>
#include <set>

#include "homesight/alias.h"
#include "shared_types.h"

namespace homesight {

Registry::Registry() { register_shared_types(*this); }

static std::string origin(const std::string& plugin, const std::string& file) {
  return file.empty() ? "plugin '" + plugin + "'" : "plugin '" + plugin + "' (" + file + ")";
}

void Registry::add_node(Contract contract, std::function<std::unique_ptr<Node>()> factory) {
  const std::string type = contract.type();
  auto it = nodes_.find(type);
  if (it != nodes_.end()) {
    errors_.push_back("node type '" + type + "' is registered twice: by " + origin(it->second.plugin, it->second.file) +
                      " and by " + origin(cur_plugin_, cur_file_));
    return;
  }
  nodes_.emplace(type, NodeType{cur_library_, std::move(contract), std::move(factory), cur_plugin_, cur_file_});
}

void Registry::add_component(const std::string& kind, const std::string& name, const std::string& doc,
                             std::function<std::shared_ptr<Component>()> factory) {
  const std::string key = kind + "/" + name;
  auto it = components_.find(key);
  if (it != components_.end()) {
    errors_.push_back("component '" + name + "' of kind '" + kind + "' is registered twice: by " +
                      origin(it->second.plugin, it->second.file) + " and by " + origin(cur_plugin_, cur_file_));
    return;
  }
  components_.emplace(key, ComponentType{cur_library_, kind, name, doc, std::move(factory), cur_plugin_, cur_file_});
}

void Registry::add_type(TypeOps ops) {
  ops.plugin = cur_plugin_;
  ops.library = cur_library_;
  auto it = types_.find(ops.name);
  if (it != types_.end()) {
    errors_.push_back("value type '" + ops.name + "' is registered twice: by plugin '" + it->second.plugin +
                      "' and by " + origin(cur_plugin_, cur_file_));
    return;
  }
  types_.emplace(ops.name, std::move(ops));
}

// Aliases (homesight/alias.h). The old name is an entry of nodes_ without a factory (so
// Registry's layout, which plugins compile against, stays as it is); which type it names is kept
// here, for the process: an alias is a fact of the plugin's code, the same in every registry.
namespace {
std::mutex alias_mutex;
std::map<std::string, std::string> alias_targets;  // old name -> new name
std::set<std::string> aliases_warned;
thread_local bool quiet_alias_lookup = false;  // node_aliases() looks them up without the warning

std::string alias_target(const std::string& old_type) {
  const std::lock_guard<std::mutex> lock(alias_mutex);
  auto it = alias_targets.find(old_type);
  return it == alias_targets.end() ? std::string() : it->second;
}

// Once per old name and process: loading and running a pipeline looks its types up many times.
void warn_deprecated(const std::string& old_type, const std::string& new_type) {
  const std::lock_guard<std::mutex> lock(alias_mutex);
  if (!aliases_warned.insert(old_type).second) return;
  std::cerr << "warning: node type '" << old_type << "' is deprecated; use '" << new_type << "'\n";
}
}  // namespace

void alias_node(Registry& r, const std::string& old_type, const std::string& new_type) {
  quiet_alias_lookup = true;
  const bool taken = r.find_node(old_type) != nullptr;
  quiet_alias_lookup = false;
  if (taken) {  // add_node reports the name registered twice, and the alias is not kept
    Contract c;
    c.set_type(old_type);
    r.add_node(std::move(c), {});
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(alias_mutex);
    alias_targets[old_type] = new_type;
  }
  Contract c;
  c.set_type(old_type);
  c.doc("deprecated name of " + new_type);
  r.add_node(std::move(c), {});
}

std::vector<std::pair<std::string, std::string>> node_aliases(const Registry& r) {
  std::map<std::string, std::string> all;
  {
    const std::lock_guard<std::mutex> lock(alias_mutex);
    all = alias_targets;
  }
  std::vector<std::pair<std::string, std::string>> out;
  quiet_alias_lookup = true;
  for (const auto& [from, to] : all)
    if (const NodeType* t = r.find_node(from); t && t->contract.type() == to) out.emplace_back(from, to);
  quiet_alias_lookup = false;
  return out;
}

const NodeType* Registry::find_node(const std::string& type) const {
  auto it = nodes_.find(type);
  if (it == nodes_.end()) return nullptr;
  if (it->second.factory) return &it->second;
  const std::string target = alias_target(type);
  auto to = target.empty() ? nodes_.end() : nodes_.find(target);
  if (to == nodes_.end() || !to->second.factory) return nullptr;  // an alias of a type not loaded
  if (!quiet_alias_lookup) warn_deprecated(type, target);
  return &to->second;
}
const ComponentType* Registry::find_component(const std::string& kind, const std::string& name) const {
  auto it = components_.find(kind + "/" + name);
  return it == components_.end() ? nullptr : &it->second;
}
const TypeOps* Registry::find_type(const std::string& name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::node_types() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : nodes_)
    if (v.factory) out.push_back(k);  // not the aliases
  return out;
}
std::vector<std::string> Registry::component_names(const std::string& kind) const {
  std::vector<std::string> out;
  for (const auto& [k, v] : components_)
    if (v.kind == kind) out.push_back(v.name);
  return out;
}
std::vector<const ComponentType*> Registry::components() const {
  std::vector<const ComponentType*> out;
  for (const auto& [k, v] : components_) out.push_back(&v);
  return out;
}
std::vector<const TypeOps*> Registry::types() const {
  std::vector<const TypeOps*> out;
  for (const auto& [k, v] : types_) out.push_back(&v);
  return out;
}

namespace {
// Owns a node and, after it, the library its code lives in: the node must die first.
struct NodeHolder {
  std::shared_ptr<void> library;
  std::unique_ptr<Node> node;
  ~NodeHolder() { node.reset(); }
};
struct ComponentHolder {
  std::shared_ptr<void> library;
  std::shared_ptr<Component> component;
  ~ComponentHolder() { component.reset(); }
};
}  // namespace

std::shared_ptr<Node> Registry::create(const std::string& type) const {
  const NodeType* t = find_node(type);
  if (!t) throw config_error("unknown node type '" + type + "'" + did_you_mean(type, node_types()));
  auto holder = std::make_shared<NodeHolder>();
  holder->library = t->library;
  holder->node = t->factory();
  Node* raw = holder->node.get();
  return std::shared_ptr<Node>(holder, raw);
}

std::shared_ptr<Component> Registry::create_component(const std::string& kind, const std::string& name) const {
  const ComponentType* t = find_component(kind, name);
  if (!t)
    throw config_error("no component '" + name + "' of kind '" + kind + "'" +
                       did_you_mean(name, component_names(kind)));
  auto holder = std::make_shared<ComponentHolder>();
  holder->library = t->library;
  holder->component = t->factory();
  Component* raw = holder->component.get();
  return std::shared_ptr<Component>(holder, raw);
}

void Registry::begin_plugin(std::string name, std::string file, std::shared_ptr<void> library) {
  cur_plugin_ = std::move(name);
  cur_file_ = std::move(file);
  cur_library_ = std::move(library);
}
void Registry::end_plugin() {
  cur_plugin_ = "framework";
  cur_file_.clear();
  cur_library_.reset();
}
std::vector<std::string> Registry::take_errors() {
  auto e = std::move(errors_);
  errors_.clear();
  return e;
}

}  // namespace homesight
