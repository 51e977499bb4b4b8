#pragma once
// The on-disk cache: node outputs under <dir>/<2 hex>/<key>.bin and trained state under
// <dir>/state/<key>.bin. Every file carries a magic, its own key, the type of each value and a
// checksum; anything that does not match is a miss (and gets overwritten), never a crash.
#include <string>
#include <utility>
#include <vector>

#include "executor/hash.h"
#include "homesight/node.h"
#include "homesight/registry.h"

namespace homesight::exec {

// The report shares (ProcessContext::report) of a cached unit and of every unit upstream of it
// for one sample, by each unit's static key: what a hit replays for the units it skips.
using ReportShares = std::vector<std::pair<Hash128, Json>>;

class CacheStore {
 public:
  explicit CacheStore(std::string dir) : dir_(std::move(dir)) {}

  std::string output_path(const Hash128& key) const;
  std::string state_path(const Hash128& key) const;

  // `ops[i]` serializes output port i (all non-null: the planner only caches such nodes).
  bool load_outputs(const Hash128& key, const std::vector<PortSpec>& ports, const std::vector<const TypeOps*>& ops,
                    PortValues& out, ReportShares& shares) const;
  void store_outputs(const Hash128& key, const std::vector<PortSpec>& ports, const std::vector<const TypeOps*>& ops,
                     const PortValues& out, const ReportShares& shares) const;

  // A node's saved state (the bytes of Node::save_state) and its Node::fit_report().
  bool load_state(const Hash128& key, const std::string& node_type, std::string& state, Json& fit_report) const;
  void store_state(const Hash128& key, const std::string& node_type, const std::string& state,
                   const Json& fit_report) const;

 private:
  std::string dir_;
};

}  // namespace homesight::exec
