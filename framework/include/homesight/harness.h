#pragma once
// Test one node without plugins or a pipeline: build it from a YAML snippet of parameters,
// feed typed inputs, read its outputs.
//
//   NodeHarness h(registry, "features.sprh", "angle_bins: 3\ndistance_bins: 3");
//   h.input("frame", Value::make(frame)).input("segments", Value::make(segs));
//   auto out = h.process();            // PortValues
//   auto& hist = out.get<Histograms>("histograms");
#include <memory>
#include <string>
#include <vector>

#include "homesight/node.h"
#include "homesight/registry.h"

namespace homesight {

class NodeHarness {
 public:
  // `params_yaml`: a YAML mapping of parameter values (validated like a pipeline's).
  NodeHarness(const Registry& registry, const std::string& type, const std::string& params_yaml = "");

  NodeHarness& input(const std::string& port, Value v);  // appends (call twice for `multiple`)
  NodeHarness& sample(SampleInfo info);
  PortValues process();  // runs one sample; inputs are cleared afterwards
  // What ProcessContext::fitting() says in process() (false, as in a run, until set).
  NodeHarness& fitting(bool on) {
    fitting_ = on;
    return *this;
  }
  // Fits the node on `samples` through fit_start / fit_sample / fit_finish, as a fit pass does.
  void fit(const std::vector<TrainingSample>& samples);
  std::vector<TrainingSample>& training() { return training_; }
  // Make a TrainingSample with this node's input ports, for fit().
  TrainingSample training_sample(SampleInfo info) const;
  Node& node() { return *node_; }
  const Contract& contract() const { return *contract_; }
  const Params& params() const { return params_; }

 private:
  [[maybe_unused]] const Registry& registry_;
  const Contract* contract_;
  std::shared_ptr<Node> node_;
  Params params_;
  PortValues inputs_;
  SampleInfo sample_;
  bool fitting_ = false;
  std::vector<TrainingSample> training_;
  std::string artifact_dir_;
};

}  // namespace homesight
