#pragma once
// The `homesight` command line: one function per subcommand, sharing argument parsing and the
// plugin registry set-up.
#include <exception>
#include <string>
#include <vector>

#include "homesight/registry.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/plugin_loader.h"

namespace homesight::cli {

// Arguments after the subcommand name, with helpers for `--flag value` / `--flag=value`.
class Args {
 public:
  explicit Args(std::vector<std::string> args) : args_(std::move(args)) {}
  bool flag(const std::string& name);                         // consumes --name
  bool option(const std::string& name, std::string& value);   // consumes --name V or --name=V
  std::vector<std::string> options(const std::string& name);  // every occurrence (repeatable)
  std::vector<std::string> positional();                      // what is left; errors on unknown --options
  bool help() { return flag("--help") || flag("-h"); }
  // Cuts the arguments at each `separator`: this keeps what comes before the first, and the
  // parts after each are returned in order (`sweep A.yaml ... --and B.yaml ...`).
  std::vector<Args> split_at(const std::string& separator);

 private:
  std::vector<std::string> args_;
};

// The options every command that runs a pipeline shares: --threads N (default 0: all cores),
// --cache DIR, --no-cache.
void read_execution_options(Args& args, RunOptions& opt);

// Before a run writes into `out_dir`: a directory that holds a run of another pipeline or
// configuration (its config.resolved.yaml differs from `g`'s) is refused, unless `force`, which
// first removes that run's files (its state/ would otherwise be kept beside the new run's).
// --resume is checked on its own (it must match).
void claim_run_dir(const std::string& out_dir, const Graph& g, bool force);

// A registry with every plugin on the search path (plus --plugin-path dirs) loaded.
struct Environment {
  Registry registry;
  std::vector<PluginRecord> plugins;
};
void load_environment(Environment& env, const std::vector<std::string>& plugin_dirs);
// Prints a warning for each plugin the loader refused.
void warn_refused(const Environment& env);
// runs/<pipeline>-<timestamp>, where `run` writes when --out is not given.
std::string default_run_dir(const Graph& g);
// Prints what the eval nodes found (stdout) and a one-line summary (stderr); returns the exit code.
int report_run(const RunSummary& s);

// Exit codes (docs/architecture.md): 0 ok, 2 config error (nothing ran), 3 some samples failed, 1 otherwise.
constexpr int kExitOk = 0, kExitFailure = 1, kExitConfig = 2, kExitSamplesFailed = 3;

// Prints what stopped a command (every diagnostic of ConfigErrors, an Error's description) to
// stderr and returns its exit code.
int report_exception(std::exception_ptr failure);

// Each returns the process exit code. `plugin_dirs` are the --plugin-path values.
int cmd_run(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_validate(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_inspect(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_graph(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_plugins(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_simulate(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_learn(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_sweep(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_merge(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_report(Args& args, const std::vector<std::string>& plugin_dirs);
// ROS 1 (plugins/ros/src/cli/); without ROS at build time they only say so.
int cmd_bag(Args& args, const std::vector<std::string>& plugin_dirs);
int cmd_ros(Args& args, const std::vector<std::string>& plugin_dirs);

}  // namespace homesight::cli
