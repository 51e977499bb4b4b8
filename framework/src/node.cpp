#include "homesight/node.h"

#include <filesystem>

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
// A streaming node called with the whole set (a test, the harness) streams it, so it need not
// write fit() as well.
void Node::fit(const std::vector<TrainingSample>& samples) {
  if (!fit_streams()) return;
  fit_start();
  for (const auto& s : samples)
    if (!fit_sample(s)) break;
  fit_finish();
}
bool Node::fit_streams() const { return false; }
void Node::fit_start() {}
bool Node::fit_sample(const TrainingSample&) {
  throw internal_error("fit_sample() called on a node that does not stream its fit (fit_streams() is false)");
}
void Node::fit_finish() {}
void Node::save_state(std::ostream&) const {}
void Node::load_state(std::istream&) {}
void Node::reset() {}
void Node::add_to_report(const SampleInfo&, const Json&) {}
Json Node::fit_report() const { return nullptr; }
Json Node::report() { return nullptr; }
void Node::write_artifacts(const std::string&) {}

}  // namespace homesight
