// homesight: run, validate, inspect and draw pipelines; list plugins; simulate data; learn objects;
// sweep parameters and merge sweep shards; write reports.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"
#include "homesight/error.h"
#include "homesight/runtime/allocator.h"

using namespace homesight;

namespace {

const char* kUsage = R"(usage: homesight [--plugin-path DIR]... [--isolate-plugins] <command> [options]

commands:
  run PIPELINE       run a pipeline (fit trainable nodes, then stream the test source)
  validate PIPELINE  check a pipeline; exit 0 when valid, 2 with every error otherwise
  inspect [TYPE]     list node types and components with their ports and parameters
  graph PIPELINE     print the pipeline as Graphviz DOT
  plugins            list every plugin found, loaded or refused
  simulate           render a simulated Kinect dataset
  learn              add a dataset's objects to a model store (incremental learning)
  sweep PIPELINE     run a pipeline over a grid of parameter values (--grid, --zip, --shard)
  merge DIR...       join a sweep's shard directories into table.csv and table.md
  report DIR         write DIR/report.html about a run or sweep directory (self-contained HTML)
  bag BAG            list a ROS 1 bag's topics, types, counts and rates (builds with ROS only)
  ros PIPELINE       run a pipeline as a live ROS 1 node on its ros.bag source's topics (ROS only)

options (before or after the command):
  --plugin-path DIR  look for plugins (libhomesight_*.so) in DIR too (repeatable)
  --isolate-plugins  load each plugin in a child process first: one whose initialisers crash
                     or hang is refused with a warning naming it, instead of ending the
                     command (also HOMESIGHT_ISOLATE_PLUGINS=1; on with run --isolate). Without
                     it, a crash while loading ends the command naming the file

Run `homesight <command> --help` for a command's options.
exit codes: 0 ok, 2 config error (nothing ran), 3 some samples failed, 1 anything else
)";

}  // namespace

namespace homesight::cli {

int report_exception(std::exception_ptr failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const ConfigErrors& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
    return kExitConfig;
  } catch (const Error& e) {
    std::cerr << e.describe() << "\n";
    return e.category() == ErrorCategory::Config ? kExitConfig : kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailure;
  } catch (...) {
    std::cerr << "error: unknown exception\n";
    return kExitFailure;
  }
}

}  // namespace homesight::cli

int main(int argc, char** argv) {
  keep_freed_memory();
  std::vector<std::string> plugin_dirs;
  std::vector<std::string> rest;
  std::string command;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (command.empty() && a == "--plugin-path" && i + 1 < argc) {
      plugin_dirs.push_back(argv[++i]);
    } else if (command.empty() && a.rfind("--plugin-path=", 0) == 0) {
      plugin_dirs.push_back(a.substr(14));
    } else if (command.empty() && a == "--isolate-plugins") {
      rest.push_back(a);
    } else if (command.empty() && (a == "--help" || a == "-h")) {
      std::cout << kUsage;
      return cli::kExitOk;
    } else if (command.empty() && a.rfind("-", 0) != 0) {
      command = a;
    } else {
      rest.push_back(a);
    }
  }
  if (command.empty()) {
    std::cerr << kUsage;
    return cli::kExitConfig;
  }
  // --plugin-path may also follow the command.
  std::vector<std::string> args;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == "--plugin-path" && i + 1 < rest.size())
      plugin_dirs.push_back(rest[++i]);
    else if (rest[i].rfind("--plugin-path=", 0) == 0)
      plugin_dirs.push_back(rest[i].substr(14));
    else
      args.push_back(rest[i]);
  }
  // A plugin whose initialisers crash would take the command down: under isolation each one is
  // loaded in a child first (plugin_loader.h). A sample-isolating run isolates its plugins too.
  std::vector<std::string> kept;
  bool isolate_plugins = false;
  for (const auto& a : args) {
    if (a == "--isolate-plugins")
      isolate_plugins = true;
    else
      kept.push_back(a);
    if ((command == "run" || command == "sweep") &&
        (a == "--isolate" || a == "--sample-timeout" || a.rfind("--sample-timeout=", 0) == 0))
      isolate_plugins = true;
  }
  args = std::move(kept);
  if (isolate_plugins) ::setenv("HOMESIGHT_ISOLATE_PLUGINS", "1", 1);
  cli::Args parsed(args);
  try {
    if (command == "run") return cli::cmd_run(parsed, plugin_dirs);
    if (command == "validate") return cli::cmd_validate(parsed, plugin_dirs);
    if (command == "inspect") return cli::cmd_inspect(parsed, plugin_dirs);
    if (command == "graph") return cli::cmd_graph(parsed, plugin_dirs);
    if (command == "plugins") return cli::cmd_plugins(parsed, plugin_dirs);
    if (command == "simulate") return cli::cmd_simulate(parsed, plugin_dirs);
    if (command == "learn") return cli::cmd_learn(parsed, plugin_dirs);
    if (command == "sweep") return cli::cmd_sweep(parsed, plugin_dirs);
    if (command == "merge") return cli::cmd_merge(parsed, plugin_dirs);
    if (command == "report") return cli::cmd_report(parsed, plugin_dirs);
    if (command == "bag") return cli::cmd_bag(parsed, plugin_dirs);
    if (command == "ros") return cli::cmd_ros(parsed, plugin_dirs);
  } catch (...) {
    return cli::report_exception(std::current_exception());
  }
  std::cerr << "error: unknown command '" << command << "'"
            << did_you_mean(command, {"run", "validate", "inspect", "graph", "plugins", "simulate", "learn", "sweep",
                                      "merge", "report", "bag", "ros"})
            << "\n"
            << kUsage;
  return cli::kExitConfig;
}
