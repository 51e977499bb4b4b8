#include <unistd.h>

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

std::vector<Args> Args::split_at(const std::string& separator) {
  std::vector<Args> parts;
  std::vector<std::string> kept;
  std::vector<std::string>* into = &kept;
  std::vector<std::vector<std::string>> rest;
  for (auto& a : args_) {
    if (a == separator) {
      rest.emplace_back();
      into = &rest.back();
      continue;
    }
    into->push_back(std::move(a));
  }
  args_ = std::move(kept);
  for (auto& r : rest) parts.emplace_back(std::move(r));
  return parts;
}

std::vector<std::string> Args::positional() {
  for (const auto& a : args_)
    if (a.size() > 1 && a[0] == '-') throw config_error("unknown option '" + a + "' (see --help)");
  return args_;
}

namespace {
bool parse_seconds(const std::string& text, double& seconds) {
  std::size_t used = 0;
  try {
    seconds = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && seconds > 0 && seconds < 1e6;
}
}  // namespace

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
  // A bar needs a terminal; a log (a batch job's, reproduce.sh > file) keeps a line every 30 s.
  std::string progress = "auto";
  args.option("--progress", progress);
  opt.progress_log_seconds = 0;
  if (progress == "auto")
    opt.progress = isatty(STDERR_FILENO);
  else if (progress == "bar" || progress == "off")
    opt.progress = progress == "bar";
  else if (progress == "log")
    opt.progress = false, opt.progress_log_seconds = 30;
  else if (progress.rfind("log:", 0) == 0 && parse_seconds(progress.substr(4), opt.progress_log_seconds))
    opt.progress = false;
  else
    throw config_error("--progress must be auto, bar, log, log:SECONDS or off, got '" + progress + "'");
}

void claim_run_dir(const std::string& out_dir, const Graph& g, bool force) {
  namespace fs = std::filesystem;
  std::string previous;
  if (out_dir.empty() || !exec::read_file(out_dir + "/config.resolved.yaml", previous) || previous == g.resolved_yaml)
    return;
  if (!force)
    throw config_error(
        "--out " + out_dir + " holds a run of a different pipeline or configuration (its " +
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
