#pragma once
// Shared helpers for homesight tests. The support library also provides doctest's main().
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "homesight/registry.h"

namespace homesight::test {

// A registry with the test plugin (tests/fixtures/plugins/testnodes.cpp) loaded.
Registry& test_registry();
// A registry with every real plugin of the build loaded (plugins/*).
Registry& plugin_registry();
// Paths of the build.
std::string source_dir();
std::string binary_dir();
std::string test_plugin_dir();
// Path of libhomesight_test_<stem>.so; all but testnodes are in <test_plugin_dir>/bad.
std::string test_plugin(const std::string& stem);
// ../shared/data/real next to the project, or "" when this machine does not have it.
std::string real_data_dir();

// A fresh directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "homesight-test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& rel) const { return path_ + "/" + rel; }

 private:
  std::string path_;
};

// Run the homesight CLI with arguments (shell-quoted here); returns the exit code.
struct CliResult {
  int exit_code = -1;
  std::string out, err;
};
CliResult run_cli(const std::vector<std::string>& args, const std::string& env_prefix = "");
// The homesight program this build made (for tests that start it themselves).
std::string cli_path();

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

}  // namespace homesight::test
