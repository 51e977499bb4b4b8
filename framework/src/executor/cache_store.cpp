#include "executor/cache_store.h"

#include <cstring>
#include <sstream>

#include "executor/files.h"
#include "homesight/serialize.h"

namespace homesight::exec {

namespace {

// Version 2 added the report shares and the fit report: an older entry is a miss.
constexpr char kOutputMagic[8] = {'H', 'S', 'O', 'U', 'T', '0', '0', '2'};
constexpr char kStateMagic[8] = {'H', 'S', 'S', 'T', 'A', 'T', '0', '2'};

// JSON as text in an entry (a share is small: counts and warnings). Invalid UTF-8 is replaced
// as results.json would replace it.
std::string json_text(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

// Appends the checksum of everything written so far.
std::string seal(const std::string& body) {
  std::string s = body;
  const std::uint64_t sum = fnv1a64(body.data(), body.size());
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>(sum >> (8 * i)));
  return s;
}

// Checks magic and checksum; on success `body` is the content after the magic, before the sum.
bool unseal(const std::string& file, const char (&magic)[8], std::string& body) {
  if (file.size() < 16 || std::memcmp(file.data(), magic, 8) != 0) return false;
  const std::size_t n = file.size() - 8;
  std::uint64_t sum = 0;
  for (int i = 0; i < 8; ++i) sum |= std::uint64_t(static_cast<unsigned char>(file[n + i])) << (8 * i);
  if (sum != fnv1a64(file.data(), n)) return false;
  body.assign(file, 8, n - 8);
  return true;
}

}  // namespace

std::string CacheStore::output_path(const Hash128& key) const {
  const std::string hex = key.hex();
  return dir_ + "/" + hex.substr(0, 2) + "/" + hex + ".bin";
}

std::string CacheStore::state_path(const Hash128& key) const { return dir_ + "/state/" + key.hex() + ".bin"; }

bool CacheStore::load_outputs(const Hash128& key, const std::vector<PortSpec>& ports,
                              const std::vector<const TypeOps*>& ops, PortValues& out, ReportShares& shares) const {
  std::string file, body;
  if (!read_file(output_path(key), file) || !unseal(file, kOutputMagic, body)) return false;
  try {
    std::istringstream is(body);
    if (bin::read_string(is) != key.hex()) return false;
    if (bin::read<std::uint64_t>(is) != ports.size()) return false;
    std::vector<Value> values(ports.size());
    for (std::size_t i = 0; i < ports.size(); ++i) {
      const std::string type = bin::read_string(is);
      const std::string blob = bin::read_string(is);
      if (type.empty()) continue;  // the node left this port empty
      if (type != ports[i].type) return false;
      std::istringstream vs(blob);
      values[i] = ops[i]->read(vs);
      if (values[i].empty() || values[i].type() != type) return false;
    }
    ReportShares read_shares;
    for (std::uint64_t n = bin::read<std::uint64_t>(is); n > 0; --n) {  // grows as entries arrive
      Hash128 unit;
      unit.hi = bin::read<std::uint64_t>(is);
      unit.lo = bin::read<std::uint64_t>(is);
      read_shares.emplace_back(unit, Json::parse(bin::read_string(is)));
    }
    shares = std::move(read_shares);
    for (std::size_t i = 0; i < ports.size(); ++i) {
      auto& slot = out.slot_values(i);
      slot.clear();
      if (!values[i].empty()) slot.push_back(std::move(values[i]));
    }
    return true;
  } catch (...) {
    return false;  // a reader that chokes on the bytes: a miss
  }
}

void CacheStore::store_outputs(const Hash128& key, const std::vector<PortSpec>& ports,
                               const std::vector<const TypeOps*>& ops, const PortValues& out,
                               const ReportShares& shares) const {
  std::ostringstream os;
  os.write(kOutputMagic, 8);
  bin::write_string(os, key.hex());
  bin::write<std::uint64_t>(os, ports.size());
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const auto& slot = out.slot_values(i);
    if (slot.empty() || slot.front().empty()) {
      bin::write_string(os, "");
      bin::write_string(os, "");
      continue;
    }
    std::ostringstream vs;
    ops[i]->write(slot.front(), vs);
    bin::write_string(os, slot.front().type());
    bin::write_string(os, vs.str());
  }
  bin::write<std::uint64_t>(os, shares.size());
  for (const auto& [unit, share] : shares) {
    bin::write<std::uint64_t>(os, unit.hi);
    bin::write<std::uint64_t>(os, unit.lo);
    bin::write_string(os, json_text(share));
  }
  try_write_file_atomic(output_path(key), seal(os.str()));  // a full disk only costs a future miss
}

bool CacheStore::load_state(const Hash128& key, const std::string& node_type, std::string& state,
                            Json& fit_report) const {
  std::string file, body;
  if (!read_file(state_path(key), file) || !unseal(file, kStateMagic, body)) return false;
  try {
    std::istringstream is(body);
    if (bin::read_string(is) != key.hex()) return false;
    if (bin::read_string(is) != node_type) return false;
    std::string s = bin::read_string(is);
    fit_report = Json::parse(bin::read_string(is));
    state = std::move(s);
    return true;
  } catch (...) {
    return false;
  }
}

void CacheStore::store_state(const Hash128& key, const std::string& node_type, const std::string& state,
                             const Json& fit_report) const {
  std::ostringstream os;
  os.write(kStateMagic, 8);
  bin::write_string(os, key.hex());
  bin::write_string(os, node_type);
  bin::write_string(os, state);
  bin::write_string(os, json_text(fit_report));
  try_write_file_atomic(state_path(key), seal(os.str()));
}

}  // namespace homesight::exec
