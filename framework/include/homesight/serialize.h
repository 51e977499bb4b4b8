#pragma once
// Small binary helpers for node state and cached values: little-endian host layout, length-
// prefixed containers. Readers throw Error(Data) on truncated input instead of reading garbage.
#include <algorithm>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "homesight/error.h"

namespace homesight::bin {

template <class T>
void write(std::ostream& os, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>, "write() takes plain data");
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
T read(std::istream& is) {
  static_assert(std::is_trivially_copyable_v<T>, "read() takes plain data");
  T v{};
  if (!is.read(reinterpret_cast<char*>(&v), sizeof(T))) throw data_error("truncated binary data");
  return v;
}

// Guards every length read from a file so a corrupt header cannot ask for terabytes.
constexpr std::uint64_t kMaxElements = std::uint64_t(1) << 31;

inline void write_string(std::ostream& os, const std::string& s) {
  write<std::uint64_t>(os, s.size());
  os.write(s.data(), static_cast<std::streamsize>(s.size()));
}
// Reads `n` elements, growing the buffer as the data arrives (1 MiB at a time), so a corrupt
// length costs at most about what the stream really holds, not the length it claims.
constexpr std::uint64_t kReadChunkBytes = std::uint64_t(1) << 20;
template <class T>
std::vector<T> read_array(std::istream& is, std::uint64_t n) {
  static_assert(std::is_trivially_copyable_v<T>, "read_array() takes plain data");
  if (n > kMaxElements) throw data_error("corrupt binary data: length " + std::to_string(n));
  const std::uint64_t per_chunk = sizeof(T) >= kReadChunkBytes ? 1 : kReadChunkBytes / sizeof(T);
  std::vector<T> v;
  while (v.size() < n) {
    const std::size_t at = v.size();
    const auto chunk = static_cast<std::size_t>(std::min<std::uint64_t>(n - at, per_chunk));
    v.resize(at + chunk);
    if (!is.read(reinterpret_cast<char*>(v.data() + at), static_cast<std::streamsize>(chunk * sizeof(T))))
      throw data_error("truncated binary data");
  }
  return v;
}

inline std::string read_string(std::istream& is) {
  auto n = read<std::uint64_t>(is);
  if (n > kMaxElements) throw data_error("corrupt binary data: string length " + std::to_string(n));
  const std::vector<char> bytes = read_array<char>(is, n);
  return std::string(bytes.begin(), bytes.end());
}
template <class T>
void write_vector(std::ostream& os, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>, "write_vector() takes plain data");
  write<std::uint64_t>(os, v.size());
  os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
std::vector<T> read_vector(std::istream& is) {
  static_assert(std::is_trivially_copyable_v<T>, "read_vector() takes plain data");
  auto n = read<std::uint64_t>(is);
  if (n > kMaxElements) throw data_error("corrupt binary data: vector length " + std::to_string(n));
  return read_array<T>(is, n);
}

}  // namespace homesight::bin
