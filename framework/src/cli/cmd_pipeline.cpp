// run / validate / graph: the subcommands that load a pipeline.
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "cli.h"
#include "executor/files.h"
#include "homesight/json.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "isolate.h"

namespace homesight::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

struct PipelineArgs {
  std::string path;
  LoadOptions load;
};

PipelineArgs pipeline_args(Args& args) {
  PipelineArgs p;
  p.load.sets = args.options("--set");
  p.load.vars = args.options("--var");
  return p;
}

std::string take_pipeline(Args& args, const char* command) {
  auto pos = args.positional();
  if (pos.size() != 1)
    throw config_error(std::string("homesight ") + command + " takes one PIPELINE file (see --help)");
  return pos[0];
}

// "2048" (MB), "512M", "2G", "1.5G" → bytes.
std::uint64_t parse_memory(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = text.substr(used);
  double scale = 1024.0 * 1024.0;
  if (unit == "G" || unit == "g" || unit == "GB")
    scale *= 1024.0;
  else if (unit == "K" || unit == "k" || unit == "KB")
    scale /= 1024.0;
  else if (!(unit.empty() || unit == "M" || unit == "m" || unit == "MB"))
    used = 0;
  if (used == 0 || !(v > 0))
    throw config_error("--max-memory expects a size such as 2048 (MB), 512M or 2G, got '" + text + "'");
  return std::uint64_t(v * scale);
}

// --max-memory: an address-space limit on this process (and a worker it forks), so an
// allocation past it throws std::bad_alloc in the node that asked, which fails that sample.
void limit_memory(std::uint64_t bytes, const std::string& text) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  (void)bytes;
  throw config_error("--max-memory " + text +
                     ": not available in a sanitizer build (its shadow memory is address space too)");
#else
  rlimit lim{};
  lim.rlim_cur = lim.rlim_max = bytes;
  if (setrlimit(RLIMIT_AS, &lim) != 0)
    throw config_error("--max-memory " + text + ": cannot set the limit (" + std::string(std::strerror(errno)) + ")");
#endif
}

// --resume DIR: the directory must hold a run of this very pipeline (same resolved config).
// Returns that run's results.json when it finished (not interrupted), else null.
Json finished_run(const Graph& g, const RunOptions& opt) {
  if (opt.out_dir.empty()) throw config_error("--resume needs --out DIR, the run directory to resume");
  if (!opt.use_cache)
    throw config_error("--resume needs the cache (it is where finished samples are kept); drop --no-cache");
  std::string previous;
  if (!exec::read_file(opt.out_dir + "/config.resolved.yaml", previous)) return nullptr;  // killed before it began
  if (previous != g.resolved_yaml)
    throw config_error("--resume: '" + opt.out_dir +
                       "' holds a run of a different pipeline (its config.resolved.yaml " +
                       "differs from this one's, parameters and --set/--var included); use another --out");
  std::string text;
  if (!exec::read_file(opt.out_dir + "/results.json", text)) return nullptr;
  Json results = Json::parse(text, nullptr, false);
  if (!results.is_object() || results.value("interrupted", true)) return nullptr;
  return results;
}

}  // namespace

void warn_refused(const Environment& env) {
  for (const auto& p : env.plugins)
    if (!p.loaded) std::cerr << "warning: plugin refused: " << p.reason << "\n";
}

std::string default_run_dir(const Graph& g) {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return "runs/" + g.name + "-" + buf;
}

int report_run(const RunSummary& s) {
  // What the eval nodes found goes to stdout (the run directory has it all as JSON).
  if (s.results.contains("nodes") && !s.results["nodes"].empty())
    std::cout << s.results["nodes"].dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
  std::cerr << "homesight: " << s.samples << " samples, " << s.failed << " failed"
            << (s.interrupted ? ", interrupted" : "") << "; run directory " << s.out_dir << "\n";
  return s.exit_code();
}

int cmd_validate(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout << "usage: homesight validate PIPELINE [--set node.param=value]... [--var name=value]...\n"
                 "Checks the pipeline (YAML, node types, parameters, wiring, types) and runs nothing.\n"
                 "Exit 0 when valid; 2 with every error as FILE:LINE:COL: error: ... otherwise.\n";
    return kExitOk;
  }
  PipelineArgs p = pipeline_args(args);
  p.path = take_pipeline(args, "validate");
  Environment env;
  load_environment(env, plugin_dirs);
  warn_refused(env);
  Graph g = load_graph(p.path, env.registry, p.load);
  std::cout << p.path << ": valid (" << g.nodes.size() << " nodes, " << g.sources.size() << " sources)\n";
  return kExitOk;
}

int cmd_graph(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout << "usage: homesight graph PIPELINE [--set ...] [--var ...]\n"
                 "Prints the pipeline as Graphviz DOT (port types on edges, non-default parameters on nodes):\n"
                 "  homesight graph pipelines/demo.yaml | dot -Tsvg > demo.svg\n";
    return kExitOk;
  }
  PipelineArgs p = pipeline_args(args);
  p.path = take_pipeline(args, "graph");
  Environment env;
  load_environment(env, plugin_dirs);
  Graph g = load_graph(p.path, env.registry, p.load);
  std::cout << to_dot(g);
  return kExitOk;
}

int cmd_run(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout << "usage: homesight run PIPELINE [options]\n"
                 "  --set node.param=value  override a parameter (type-checked; repeatable)\n"
                 "  --var name=value        override a pipeline variable (repeatable)\n"
                 "  --out DIR               run directory (default runs/<pipeline>-<timestamp>)\n"
                 "  --threads N             samples in parallel (default: the pipeline's settings.threads)\n"
                 "  --state DIR             trained state from DIR/<node>.bin or DIR/state/<node>.bin (a run\n"
                 "                          directory) instead of the cache or a fit; the fit source is not read\n"
                 "  --tap NODE.PORT         write every value of a port to DIR/taps/NODE.PORT.jsonl (repeatable)\n"
                 "  --cache DIR             cache directory (default .homesight-cache)\n"
                 "  --no-cache              compute everything, read and write no cache\n"
                 "  --progress MODE         auto (a bar on a terminal, else nothing), bar, log (a line every\n"
                 "                          30 s, or log:SECONDS: phase, samples, rate, ETA) or off\n"
                 "  --on-error skip|abort   per-sample failure policy (default: the pipeline's, skip)\n"
                 "  --force                 replace the run in --out DIR even when it is another pipeline's\n"
                 "                          or configuration's (refused otherwise)\n"
                 "  --resume                finish the run in --out DIR that was killed or interrupted: samples\n"
                 "                          computed before come from the cache; the results are those of an\n"
                 "                          uninterrupted run (nothing to do when DIR's run finished)\n"
                 "  --isolate               run the samples in a worker process: a sample that crashes it\n"
                 "                          (a segfault in a plugin) is skipped and recorded in errors.json, and\n"
                 "                          a new worker carries on from the cache\n"
                 "  --sample-timeout S      a sample running longer than S seconds is stopped and skipped\n"
                 "                          (implies --isolate)\n"
                 "  --max-memory SIZE       address-space limit, e.g. 2G or 512M: an allocation past it fails\n"
                 "                          the sample that asked (std::bad_alloc), readers refuse files that\n"
                 "                          would not fit\n"
                 "Writes config.resolved.yaml, plugins.json, profile.json, errors.json, then results.json.\n"
                 "Exit 0 ok, 2 config error, 3 some samples failed, 1 otherwise.\n";
    return kExitOk;
  }
  PipelineArgs p = pipeline_args(args);
  RunOptions opt;
  std::string value;
  read_execution_options(args, opt);
  args.option("--out", opt.out_dir);
  args.option("--state", opt.state_dir);
  if (args.option("--on-error", value)) {
    if (value == "skip")
      opt.on_error = int(OnError::Skip);
    else if (value == "abort")
      opt.on_error = int(OnError::Abort);
    else
      throw config_error("--on-error expects skip or abort, got '" + value + "'");
  }
  opt.taps = args.options("--tap");
  const bool resume = args.flag("--resume");
  const bool force = args.flag("--force");
  if (resume && force)
    throw config_error(
        "--resume and --force contradict each other: --resume continues the run in --out, --force replaces it");
  SuperviseOptions supervision;
  bool isolate = args.flag("--isolate");
  if (args.option("--sample-timeout", value)) {
    try {
      supervision.sample_timeout_s = std::stod(value);
    } catch (const std::exception&) {
      supervision.sample_timeout_s = -1;
    }
    if (!(supervision.sample_timeout_s > 0))
      throw config_error("--sample-timeout expects seconds > 0, got '" + value + "'");
    isolate = true;
  }
  if (args.option("--max-memory", value)) limit_memory(parse_memory(value), value);
  p.path = take_pipeline(args, "run");

  Environment env;
  load_environment(env, plugin_dirs);
  warn_refused(env);
  for (const auto& rec : env.plugins)
    if (rec.conflict) return kExitConfig;
  Graph g = load_graph(p.path, env.registry, p.load);
  if (resume) {
    const Json before = finished_run(g, opt);
    if (!before.is_null()) {
      const auto failed = before.value("failed", std::size_t(0));
      std::cerr << "homesight: the run in " << opt.out_dir << " finished before (" << failed
                << " failed samples); nothing to resume\n";
      return failed ? kExitSamplesFailed : kExitOk;
    }
  }
  if (!resume) claim_run_dir(opt.out_dir, g, force);
  if (opt.out_dir.empty()) opt.out_dir = default_run_dir(g);
  opt.plugins = env.plugins;
  opt.stop = &g_stop;
  auto execute = [&](const Isolation* isolation) {
    RunOptions o = opt;
    o.isolation = isolation;
    std::signal(SIGINT, on_sigint);
    RunSummary s = run(g, env.registry, o);
    std::signal(SIGINT, SIG_DFL);
    return s;
  };
  if (isolate) {
    if (opt.threads > kMaxWorkerSlots)
      throw config_error("--isolate runs at most " + std::to_string(kMaxWorkerSlots) + " threads");
    return supervise(supervision, [&](const Isolation& isolation) { return report_run(execute(&isolation)); });
  }
  return report_run(execute(nullptr));
}

}  // namespace homesight::cli
