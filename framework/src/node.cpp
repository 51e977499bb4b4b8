#include "homesight/node.h"

#include <filesystem>
#include <utility>

namespace homesight {

PortValues::PortValues(const std::vector<PortSpec>* ports) : ports_(ports), values_(ports ? ports->size() : 0) {}

std::size_t PortValues::slot(const std::string& port) const {
  if (ports_)
    for (std::size_t i = 0; i < ports_->size(); ++i)
      if ((*ports_)[i].name == port) return i;
  throw internal_error("no port '" + port + "' in this node's contract").port(port);
}

bool PortValues::has(const std::string& port) const { return !values_[slot(port)].empty(); }

const Value& PortValues::get(const std::string& port) const {
  const auto& v = values_[slot(port)];
  if (v.empty()) throw internal_error("input '" + port + "' is not connected or has no value").port(port);
  if (v.size() > 1) throw internal_error("input '" + port + "' has several values: use all()").port(port);
  return v.front();
}

const std::vector<Value>& PortValues::all(const std::string& port) const { return values_[slot(port)]; }

void PortValues::set(const std::string& port, Value v) {
  std::size_t i = slot(port);
  const std::string& want = (*ports_)[i].type;
  if (!v.empty() && want != v.type())
    throw internal_error("port '" + port + "' is declared " + want + " but was given a " + v.type()).port(port);
  values_[i].assign(1, std::move(v));
}

std::string ProcessContext::artifact_dir() const {
  std::filesystem::create_directories(artifact_dir_);
  return artifact_dir_;
}

Node::~Node() = default;
void Node::configure(const Params&) {}
void Node::fit_start() {}
// A trainable node that overrides nothing learns nothing, but still sees the whole pass.
bool Node::fit_sample(const TrainingSample&) { return true; }
void Node::fit_finish() {}
void Node::save_state(std::ostream&) const {}
void Node::load_state(std::istream&) {}
void Node::reset() {}
void Node::add_to_report(const SampleInfo&, const Json&) {}
Json Node::fit_report() const { return nullptr; }
Json Node::report() { return nullptr; }
void Node::write_artifacts(const std::string&) {}

void BatchLearner::fit_start() { samples_.clear(); }
bool BatchLearner::fit_sample(const TrainingSample& sample) {
  samples_.push_back(sample);
  return true;
}
void BatchLearner::fit_finish() { fit_all(std::exchange(samples_, {})); }

}  // namespace homesight
