#pragma once
// The header every persisted classifier state starts with: a magic tag and a format version, so
// a file of another kind or version is refused with a message instead of being misread.
#include <array>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <string>

#include "homesight/serialize.h"

namespace homesight::classifiers {

using Magic = std::array<char, 8>;

inline void write_header(std::ostream& os, const Magic& magic, std::uint32_t version) {
  os.write(magic.data(), static_cast<std::streamsize>(magic.size()));
  bin::write<std::uint32_t>(os, version);
}

// `what` names the state in messages ("classifiers.mlp state", "model file objects/0001.bin").
inline void read_header(std::istream& is, const Magic& magic, std::uint32_t version, const std::string& what) {
  Magic got{};
  if (!is.read(got.data(), static_cast<std::streamsize>(got.size())) || got != magic)
    throw data_error(what + ": not a " + std::string(magic.data(), strnlen(magic.data(), magic.size())) +
                     " file (bad magic number)");
  const auto v = bin::read<std::uint32_t>(is);
  if (v != version)
    throw data_error(what + ": format version " + std::to_string(v) + ", this build reads version " +
                     std::to_string(version));
}

}  // namespace homesight::classifiers

namespace homesight::classifiers {

// Runs `read`, giving any data error that does not already name `what` that context
// ("truncated binary data" → "<what>: truncated binary data").
template <class F>
auto reading(const std::string& what, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const Error& e) {
    if (e.message().rfind(what, 0) == 0) throw;
    throw Error(e.category(), what + ": " + e.message());
  }
}

}  // namespace homesight::classifiers
