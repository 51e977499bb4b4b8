#include "executor/taps.h"

#include <set>

namespace homesight::exec {

std::vector<TapPlan> resolve_taps(const std::vector<std::string>& taps, const Graph& graph,
                                  const SourceConfig& run_source, const Registry& registry) {
  std::vector<TapPlan> out;
  std::set<std::string> seen;
  std::vector<std::string> node_names{kSourceRef};
  for (const auto& n : graph.nodes) node_names.push_back(n.name);
  for (const std::string& tap : taps) {
    if (!seen.insert(tap).second) continue;
    const std::size_t dot = tap.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == tap.size())
      throw config_error("tap '" + tap + "' is not of the form NODE.PORT");
    const std::string node = tap.substr(0, dot), port = tap.substr(dot + 1);
    TapPlan t;
    t.name = tap;
    const Contract* contract = nullptr;
    if (node == kSourceRef) {
      t.unit = 0;
      contract = run_source.node_type ? &run_source.node_type->contract : nullptr;
    } else {
      for (std::size_t k = 0; k < graph.nodes.size(); ++k)
        if (graph.nodes[k].name == node) {
          t.unit = k + 1;
          contract = graph.nodes[k].node_type ? &graph.nodes[k].node_type->contract : nullptr;
        }
      if (t.unit == 0)
        throw config_error("tap '" + tap + "': no node '" + node + "' in the pipeline" + did_you_mean(node, node_names))
            .node(node);
    }
    if (!contract) throw internal_error("tap '" + tap + "': node '" + node + "' has no resolved type").node(node);
    const auto& outs = contract->outputs();
    bool found = false;
    for (std::size_t i = 0; i < outs.size(); ++i)
      if (outs[i].name == port) {
        t.port = i;
        t.type = outs[i].type;
        found = true;
      }
    if (!found) {
      std::string names;
      for (const auto& o : outs) names += (names.empty() ? "" : ", ") + o.name;
      throw config_error("tap '" + tap + "': node '" + node + "' has no output '" + port + "'" +
                         did_you_mean(port, contract->output_names()) + " (outputs: " + names + ")")
          .node(node)
          .port(port);
    }
    t.ops = registry.find_type(t.type);
    out.push_back(std::move(t));
  }
  return out;
}

TapFiles::TapFiles(const std::string& out_dir, const std::vector<TapPlan>& taps) {
  for (const auto& t : taps)
    files_.push_back(std::make_unique<AtomicFileWriter>(out_dir + "/taps/" + t.name + ".jsonl"));
}

void TapFiles::append(const SampleResult& r) {
  for (std::size_t t = 0; t < files_.size() && t < r.tap_lines.size(); ++t)
    if (!r.tap_lines[t].empty()) files_[t]->stream() << r.tap_lines[t];
}

void TapFiles::commit() {
  for (auto& f : files_) f->commit();
}

}  // namespace homesight::exec
