#include "homesight/harness.h"

#include <filesystem>

#include "homesight/runtime/graph.h"

namespace homesight {

NodeHarness::NodeHarness(const Registry& registry, const std::string& type, const std::string& params_yaml)
    : registry_(registry) {
  const NodeType* t = registry.find_node(type);
  if (!t) throw config_error("unknown node type '" + type + "'" + did_you_mean(type, registry.node_types()));
  contract_ = &t->contract;
  Json given = params_yaml.empty() ? Json::object() : yaml_to_json(params_yaml, "<harness " + type + ">");
  if (given.is_null()) given = Json::object();
  std::vector<Diagnostic> diags;
  Json resolved =
      resolve_params(*contract_, given, registry, type, {}, SourceLocation{"<harness " + type + ">", 0, 0}, diags);
  if (!diags.empty()) throw ConfigErrors(std::move(diags));
  params_ = Params(type, resolved, &registry, contract_);
  node_ = registry.create(type);
  node_->configure(params_);
  inputs_ = PortValues(&contract_->inputs());
  artifact_dir_ = (std::filesystem::temp_directory_path() / "homesight-harness").string();
}

NodeHarness& NodeHarness::input(const std::string& port, Value v) {
  inputs_.add(inputs_.slot(port), std::move(v));
  return *this;
}

NodeHarness& NodeHarness::sample(SampleInfo info) {
  sample_ = std::move(info);
  return *this;
}

PortValues NodeHarness::process() {
  PortValues out(&contract_->outputs());
  const std::string name = contract_->type();
  ProcessContext ctx(sample_, inputs_, out, name, artifact_dir_, fitting_);
  // Inputs are for one sample: clear them whether process() returns or throws, so a test can
  // feed the next sample after an expected error.
  struct ClearInputs {
    NodeHarness& h;
    ~ClearInputs() { h.inputs_ = PortValues(&h.contract_->inputs()); }
  } clear{*this};
  // As the executor does: the sample's share of the report reaches the node, also on a throw.
  try {
    node_->process(ctx);
  } catch (...) {
    if (!ctx.report().is_null()) node_->add_to_report(sample_, ctx.report());
    throw;
  }
  if (!ctx.report().is_null()) node_->add_to_report(sample_, ctx.report());
  return out;
}

// As a fit pass does: the streaming calls, in sample order, until the node has enough.
void NodeHarness::fit(const std::vector<TrainingSample>& samples) {
  node_->fit_start();
  for (const auto& s : samples)
    if (!node_->fit_sample(s)) break;
  node_->fit_finish();
}

TrainingSample NodeHarness::training_sample(SampleInfo info) const {
  return TrainingSample{std::move(info), PortValues(&contract_->inputs())};
}

}  // namespace homesight
