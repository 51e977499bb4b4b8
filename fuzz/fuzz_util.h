#pragma once
// Shared bits of the fuzz targets: a private scratch directory (readers that take a path get the
// input through a file in it), where the build put the plugins, and a check that fails loudly.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace homesight::fuzz {

// A directory of this process's own under the temp dir, made once and removed at exit.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("homesight-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch(), ec);
    });
    return d;
  }();
  return dir;
}

inline std::string write_scratch(const std::string& name, const char* data, std::size_t size) {
  const auto path = scratch() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(data, static_cast<std::streamsize>(size));
  return path.string();
}
inline std::string write_scratch(const std::string& name, const std::string& bytes) {
  return write_scratch(name, bytes.data(), bytes.size());
}

// <build>/bin/fuzz_x → <build>
inline std::filesystem::path build_dir() {
  return std::filesystem::canonical("/proc/self/exe").parent_path().parent_path();
}

// A broken promise of the code under test: print it and abort, so libFuzzer keeps the input.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::abort();
}

// Splits `data` at each occurrence of `sep` into at most `n` parts (the last takes the rest).
inline std::vector<std::string> split(const std::string& data, const std::string& sep, std::size_t n) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  while (parts.size() + 1 < n) {
    const auto at = data.find(sep, from);
    if (at == std::string::npos) break;
    parts.push_back(data.substr(from, at - from));
    from = at + sep.size();
  }
  parts.push_back(data.substr(from));
  parts.resize(n);
  return parts;
}

}  // namespace homesight::fuzz
