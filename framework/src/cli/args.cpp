#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli.h"
#include "executor/files.h"
#include "homesight/error.h"

namespace homesight::cli {

bool Args::flag(const std::string& name) {
  for (auto it = args_.begin(); it != args_.end(); ++it)
    if (*it == name) {
      args_.erase(it);
      return true;
    }
  return false;
}

bool Args::option(const std::string& name, std::string& value) {
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (args_[i] == name) {
      if (i + 1 >= args_.size()) throw config_error("option " + name + " needs a value");
      value = args_[i + 1];
      args_.erase(args_.begin() + long(i), args_.begin() + long(i) + 2);
      return true;
    }
    if (args_[i].rfind(name + "=", 0) == 0) {
      value = args_[i].substr(name.size() + 1);
      args_.erase(args_.begin() + long(i));
      return true;
    }
  }
  return false;
}

std::vector<std::string> Args::options(const std::string& name) {
  std::vector<std::string> out;
  std::string v;
  while (option(name, v)) out.push_back(v);
  return out;
}

std::vector<std::string> Args::positional() {
  for (const auto& a : args_)
    if (a.size() > 1 && a[0] == '-') throw config_error("unknown option '" + a + "' (see --help)");
  return args_;
}

void read_execution_options(Args& args, RunOptions& opt) {
  std::string value;
  opt.threads = 0;
  if (args.option("--threads", value)) {
    std::size_t used = 0;
    long long n = 0;
    try {
      n = std::stoll(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size()) throw config_error("--threads expects a number, got '" + value + "'");
    if (n < 1 || n > kMaxThreads)
      throw config_error("--threads must be from 1 to " + std::to_string(kMaxThreads) + ", got " + value);
    opt.threads = int(n);
  }
  args.option("--cache", opt.cache_dir);
  if (args.flag("--no-cache")) opt.use_cache = false;
}

void claim_run_dir(const std::string& out_dir, const Graph& g, bool force) {
  namespace fs = std::filesystem;
  std::string previous;
  if (out_dir.empty() || !exec::read_file(out_dir + "/config.resolved.yaml", previous) || previous == g.resolved_yaml) return;
  if (!force)
    throw config_error("--out " + out_dir + " holds a run of a different pipeline or configuration (its " +
                       "config.resolved.yaml differs from this one's); use another --out, or --force to replace that run");
  std::error_code ec;
  for (const char* name : {"state", "taps", "artifacts", "config.resolved.yaml", "plugins.json", "profile.json",
                           "errors.json", "results.json", "INTERRUPTED"}) {
    fs::remove_all(fs::path(out_dir) / name, ec);
    if (ec) throw config_error("--force: cannot remove " + (fs::path(out_dir) / name).string() + ": " + ec.message());
  }
}

void load_environment(Environment& env, const std::vector<std::string>& plugin_dirs) {
  // main() sets it for --isolate-plugins, run --isolate and --sample-timeout.
  const char* isolate = std::getenv("HOMESIGHT_ISOLATE_PLUGINS");
  const bool isolated = isolate && *isolate && std::string(isolate) != "0";
  env.plugins = load_plugins(env.registry, plugin_search_path(plugin_dirs), isolated);
  for (const auto& p : env.plugins)
    if (p.conflict) std::cerr << "error: " << p.reason << "\n";
}

}  // namespace homesight::cli
