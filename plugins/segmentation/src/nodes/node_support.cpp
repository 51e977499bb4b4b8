#include "nodes/node_support.h"

#include <algorithm>

namespace homesight::seg {

const Frame& frame_input(const ProcessContext& ctx, const std::string& port) {
  const Frame& f = ctx.in<Frame>(port);
  if (!f.cloud) throw data_error("the frame has no point cloud").node(ctx.node()).port(port).sample(ctx.sample().id);
  return f;
}

void declare_timing_output(Contract& c) {
  c.output<Timing>("timing", "how long this node took on the sample, for eval.segmentation's ms_per_frame");
}

void WarningLog::add(ProcessContext& ctx, const std::string& message) const {
  Json& w = ctx.report()["warnings"];
  if (w.is_null()) w = Json::array();
  w.push_back(message);
}

void WarningLog::count(ProcessContext& ctx, const std::string& counter) const {
  Json& n = ctx.report()[counter];
  n = n.is_number_unsigned() ? n.get<std::size_t>() + 1 : std::size_t(1);
}

void WarningLog::absorb(const SampleInfo& sample, const Json& share) {
  if (!share.is_object()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [key, value] : share.items()) {
    if (key == "warnings" && value.is_array()) {
      for (const auto& m : value) {
        if (!m.is_string()) continue;
        Entry& e = entries_[m.get<std::string>()];
        if (e.samples++ == 0) e.first = sample.id;
      }
    } else if (value.is_number_unsigned()) {
      counters_[key] += value.get<std::size_t>();
    }
  }
}

void WarningLog::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
  counters_.clear();
}

std::size_t WarningLog::counter(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = counters_.find(name);
  return it == counters_.end() ? 0 : it->second;
}

Json WarningLog::report() const {
  const std::size_t frames = counter("frames");
  std::lock_guard<std::mutex> lock(mutex_);
  Json w = Json::array();
  for (const auto& [msg, e] : entries_)
    w.push_back({{"message", msg}, {"samples", e.samples}, {"first_sample", e.first}});
  return Json{{"frames", frames}, {"warnings", std::move(w)}};
}

std::vector<int> checked_indices(const ProcessContext& ctx, const std::string& port, const CloudView& view) {
  const std::size_t size = view.size;
  const auto& idx = ctx.in<Indices>(port).indices;
  std::vector<int> out;
  out.reserve(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const bool in_bounds = idx[k] >= 0 && std::size_t(idx[k]) < size;
    const bool ascending = k == 0 || idx[k] > idx[k - 1];
    if (!in_bounds || !ascending)
      throw data_error("indices on port '" + port + "' must be ascending and within the frame's " +
                       std::to_string(size) + " points (entry " + std::to_string(k) + " is " + std::to_string(idx[k]) +
                       "): is it wired to the same frame's stage?")
          .node(ctx.node())
          .port(port)
          .sample(ctx.sample().id);
    if (view.valid(std::size_t(idx[k]))) out.push_back(idx[k]);
  }
  return out;
}

}  // namespace homesight::seg
