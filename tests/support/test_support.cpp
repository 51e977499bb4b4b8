#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "homesight/runtime/plugin_loader.h"

namespace fs = std::filesystem;

namespace homesight::test {

std::string source_dir() { return HOMESIGHT_SOURCE_DIR; }
std::string binary_dir() { return HOMESIGHT_BINARY_DIR; }
std::string test_plugin_dir() { return HOMESIGHT_TEST_PLUGIN_DIR; }
std::string test_plugin(const std::string& stem) {
  return test_plugin_dir() + (stem == "testnodes" ? "" : "/bad") + "/libhomesight_test_" + stem + ".so";
}

Registry& test_registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    auto rec = load_plugin_file(*reg, test_plugin("testnodes"));
    if (!rec.loaded) FAIL("cannot load the test plugin: " << rec.reason);
    return reg;
  }();
  return *r;
}

Registry& plugin_registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    for (const auto& rec : load_plugins(*reg, {HOMESIGHT_PLUGIN_DIR}))
      if (!rec.loaded || rec.conflict) FAIL("plugin problem: " << rec.reason);
    return reg;
  }();
  return *r;
}

std::string real_data_dir() {
  fs::path p = fs::path(source_dir()).parent_path() / "shared" / "data" / "real";
  std::error_code ec;
  return fs::is_directory(p, ec) ? p.string() : std::string();
}

TempDir::TempDir(const std::string& prefix) {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    fs::path p = fs::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    std::error_code ec;
    if (fs::create_directory(p, ec)) {
      path_ = p.string();
      return;
    }
  }
  throw std::runtime_error("cannot create a temp dir");
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

static std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string cli_path() { return HOMESIGHT_CLI; }

CliResult run_cli(const std::vector<std::string>& args, const std::string& env_prefix) {
  TempDir tmp("homesight-cli");
  std::string cmd = env_prefix + " " + shell_quote(HOMESIGHT_CLI);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " >" + shell_quote(tmp / "out") + " 2>" + shell_quote(tmp / "err");
  int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(tmp / "out");
  r.err = read_file(tmp / "err");
  return r;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream f(path, std::ios::binary);
  f << text;
}

}  // namespace homesight::test
