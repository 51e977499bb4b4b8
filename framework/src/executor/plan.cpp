#include "executor/plan.h"

#include <algorithm>
#include <map>

namespace homesight::exec {

std::string canonical_json(const Json& j) {
  // nlohmann::json (not ordered_json) keeps object keys sorted.
  return nlohmann::json::parse(j.dump()).dump();
}

Hash128 base_key(const std::string& type, const NodeType& nt, const Json& params,
                 const std::vector<PluginRecord>& plugins) {
  std::string version;
  for (const auto& p : plugins)
    if (p.name == nt.plugin) version = p.version;
  // The format tag changes when a shared type's binary layout does (Segment's indices and label
  // images became runs), so old cache entries are never read as new ones.
  return Hasher()
      .add("instance")
      .add("format 4")
      .add(type)
      .add(nt.plugin)
      .add(version)
      .add(canonical_json(params))
      .done();
}

void describe_outputs(Instance& inst, const Registry& registry, int cache_setting) {
  const auto& outs = inst.contract->outputs();
  inst.output_ops.clear();
  inst.serializable = true;
  for (const auto& port : outs) {
    const TypeOps* ops = registry.find_type(port.type);
    inst.output_ops.push_back(ops);
    if (!ops || !ops->write || !ops->read) inst.serializable = false;
  }
  inst.ordered = inst.contract->concurrency() == Concurrency::Ordered;
  inst.wants_cache = cache_setting == 1 || (cache_setting != 0 && inst.contract->is_cacheable());
}

namespace {

std::size_t output_slot(const Instance& producer, const std::string& port, const NodeConfig& consumer,
                        const std::string& label) {
  const auto& outs = producer.contract->outputs();
  for (std::size_t i = 0; i < outs.size(); ++i)
    if (outs[i].name == port) return i;
  std::vector<std::string> names = producer.contract->output_names();
  const std::string what =
      producer.is_source ? "the " + label + " source ('" + producer.name + "')" : "node '" + producer.name + "'";
  throw config_error(what + " has no output '" + port + "'" + did_you_mean(port, names))
      .node(consumer.name)
      .port(port)
      .at(consumer.location);
}

}  // namespace

PhasePlan build_plan(const Graph& graph, std::vector<Instance>& nodes, Instance& source,
                     const std::vector<std::size_t>& fit_targets, const std::vector<std::size_t>& extra_roots,
                     bool use_cache) {
  PhasePlan plan;
  plan.label = fit_targets.empty() ? "run" : "fit";
  // The label heads the progress bar and each error's phase: a wave of dozens of classifiers (a
  // sweep's merged plan) is named by its first few.
  constexpr std::size_t kNamed = 4;
  for (std::size_t t : fit_targets) {
    plan.fit_targets.push_back(t + 1);
    if (plan.fit_targets.size() <= kNamed || fit_targets.size() == kNamed + 1)
      plan.label += (plan.fit_targets.size() == 1 ? " " : ", ") + graph.nodes[t].name;
  }
  if (fit_targets.size() > kNamed + 1) plan.label += " and " + std::to_string(fit_targets.size() - kNamed) + " more";
  const std::size_t n = graph.nodes.size();
  plan.units.resize(n + 1);
  plan.units[0].inst = &source;

  std::map<std::string, std::size_t> unit_of;
  for (std::size_t k = 0; k < n; ++k) unit_of[graph.nodes[k].name] = k + 1;

  const std::string source_label = plan.is_fit() ? graph.settings.fit_source : graph.settings.run_source;
  std::vector<bool> consumed(n + 1, false);
  for (std::size_t k = 0; k < n; ++k) {
    const NodeConfig& cfg = graph.nodes[k];
    UnitPlan& u = plan.units[k + 1];
    u.inst = &nodes[k];
    const auto& ins = u.inst->contract->inputs();
    u.inputs.resize(ins.size());
    for (const auto& binding : cfg.inputs) {
      std::size_t slot = ins.size();
      for (std::size_t i = 0; i < ins.size(); ++i)
        if (ins[i].name == binding.port) slot = i;
      if (slot == ins.size())
        throw config_error("node '" + cfg.name + "' has no input '" + binding.port + "'")
            .node(cfg.name)
            .port(binding.port)
            .at(binding.location);
      for (const auto& ref : binding.from) {
        std::size_t from = 0;
        if (ref.node != kSourceRef) {
          auto it = unit_of.find(ref.node);
          if (it == unit_of.end() || it->second >= k + 1)
            throw config_error("node '" + cfg.name + "' input '" + binding.port + "' reads from '" + ref.node +
                               "', which is not an earlier node")
                .node(cfg.name)
                .at(ref.location);
          from = it->second;
        }
        Edge e{from, output_slot(*plan.units[from].inst, ref.port, cfg, source_label)};
        u.inputs[slot].push_back(e);
        consumed[from] = true;
      }
    }
  }

  // Roots: for the run, sinks, ordered nodes and tapped nodes; for a fit, the targets' inputs.
  if (!plan.is_fit()) {
    std::vector<bool> root(n + 1, false);
    for (std::size_t k = 1; k <= n; ++k)
      if (!consumed[k] || plan.units[k].inst->ordered) root[k] = true;
    for (std::size_t k : extra_roots) root[k] = true;
    for (std::size_t k = 0; k <= n; ++k)
      if (root[k]) plan.roots.push_back(k);
  }

  // Needed: everything a root (or the fit target) depends on; walk consumers before producers.
  std::vector<bool> needed(n + 1, false);
  for (std::size_t r : plan.roots) needed[r] = true;
  std::size_t top = plan.is_fit() ? 0 : n;
  for (std::size_t t : plan.fit_targets) {
    top = std::max(top, t);
    for (const auto& edges : plan.units[t].inputs)
      for (const Edge& e : edges) needed[e.unit] = true;
  }
  for (std::size_t k = top + 1; k-- > 1;) {
    if (!needed[k]) continue;
    for (const auto& edges : plan.units[k].inputs)
      for (const Edge& e : edges) needed[e.unit] = true;
  }

  // Keys, cacheability, gates and the outputs consumers rely on, in dependency order.
  UnitPlan& src = plan.units[0];
  src.needed = needed[0];
  src.static_key = Hasher().add("source").add(source.base_key).done();
  if (src.needed && source.ordered) src.gate = static_cast<int>(plan.gates++);
  for (std::size_t k = 1; k <= n; ++k) {
    UnitPlan& u = plan.units[k];
    u.needed = needed[k];
    Hasher h;
    h.add("node").add(u.inst->base_key);
    if (u.inst->contract->is_phase_aware()) h.add(plan.is_fit() ? "fit pass" : "run pass");
    if (u.inst->contract->is_trainable()) {
      if (u.inst->trained)
        h.add("state").add(u.inst->state_key);
      else
        h.add("untrained");
    }
    const auto& ins = u.inst->contract->inputs();
    for (std::size_t i = 0; i < u.inputs.size(); ++i) {
      h.add(ins[i].name).add_u64(u.inputs[i].size());
      for (const Edge& e : u.inputs[i]) {
        const UnitPlan& from = plan.units[e.unit];
        h.add(from.static_key).add(from.inst->contract->outputs()[e.port].name);
        if (e.unit > 0 && (from.inst->ordered || from.after_ordered)) u.after_ordered = true;
      }
    }
    u.static_key = h.done();
    u.cacheable =
        use_cache && u.needed && u.inst->wants_cache && u.inst->serializable && !u.inst->ordered && !u.after_ordered;
    if (u.needed && u.inst->ordered) u.gate = static_cast<int>(plan.gates++);
  }
  for (std::size_t k = 1; k <= n; ++k) {
    const UnitPlan& u = plan.units[k];
    const bool target = std::find(plan.fit_targets.begin(), plan.fit_targets.end(), k) != plan.fit_targets.end();
    if (!u.needed && !target) continue;
    const auto& ins = u.inst->contract->inputs();
    for (std::size_t i = 0; i < u.inputs.size(); ++i) {
      if (ins[i].optional) continue;
      for (const Edge& e : u.inputs[i]) {
        auto& req = plan.units[e.unit].required_outputs;
        bool have = false;
        for (std::size_t p : req) have |= p == e.port;
        if (!have) req.push_back(e.port);
      }
    }
  }
  return plan;
}

Hash128 source_identity(const Instance& source, const Hash128& source_key) {
  Hasher h;
  h.add("identity").add(source_key).add_u64(source.sample_hashes.size());
  for (const auto& s : source.sample_hashes) h.add(s);
  return h.done();
}

}  // namespace homesight::exec
