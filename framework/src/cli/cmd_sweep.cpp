// sweep: run one pipeline over a grid of parameter values (docs/sweeps.md). Every point is
// validated before anything runs. Points with the same sources and settings run together as one
// merged plan (sweep_batch.h), so a stage two points configure alike is computed once per sample,
// sources included; batches run one after another through the shared disk cache, which carries
// fitted state and cacheable stages from one batch to the next.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli.h"
#include "executor/files.h"
#include "executor/hash.h"
#include "homesight/runtime/executor.h"
#include "sweep_batch.h"
#include "sweep_dir.h"

namespace fs = std::filesystem;

namespace homesight::cli {

namespace {

std::atomic<bool> g_sweep_stop{false};
extern "C" void on_sweep_sigint(int) { g_sweep_stop.store(true); }

std::string describe_point(const SweepPoint& p) {
  std::string s;
  for (const auto& a : p.sets()) s += (s.empty() ? "" : " ") + a;
  return s.empty() ? "(no parameters)" : s;
}

const char* status_of(const RunSummary& s) {
  if (s.interrupted) return "interrupted";
  return s.failed ? "failed_samples" : "ok";
}

}  // namespace

int cmd_sweep(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout
        << "usage: homesight sweep PIPELINE --grid NODE.PARAM=V1,V2,... [--grid ...] [--zip NODE.PARAM=...]... --out DIR\n"
           "  --grid NODE.PARAM=V,...  an axis; the points are every combination of the grid axes (first axis\n"
           "                           slowest). Values are YAML, split at top-level commas ([1,2] is one value)\n"
           "  --zip NODE.PARAM=V,...   axes that advance together (same length), innermost\n"
           "  --out DIR                the sweep directory (required): sweep.json, points/<id>/, table.csv, table.md\n"
           "  --threads N              samples in parallel (the points of a batch run as one plan, batches in turn)\n"
           "  --shard I/N              run only shard I (0-based) of N: a contiguous block of the points\n"
           "  --measure NAME           a table column: NODE.KEY[.SUB...], samples, failed, or NODE (all its measures);\n"
           "                           repeatable; default: the eval.* nodes' measures (every number at depth 1-2 of\n"
           "                           their results but timings), or every node's when the pipeline has no eval node\n"
           "  --set, --var             as for `run`, applied to every point (before the point's own values)\n"
           "  --cache DIR | --no-cache the cache the points share (default .homesight-cache)\n"
           "  --progress MODE          auto, bar, log (a line every 30 s: batch or point, phase, samples, ETA) or off\n"
           "  --on-error skip|abort    per-sample failure policy\n"
           "  --resume                 finish a sweep that was killed or interrupted (what re-running into the same\n"
           "                           DIR does anyway; each point's samples computed before come from the cache)\n"
           "Every point is validated first (exit 2, nothing runs, when one is not). Finished points are\n"
           "skipped when the same sweep is run again into the same DIR (resume). Join shards with\n"
           "`homesight merge DIR...`. Exit 0 ok, 2 config error, 3 some samples failed, 1 a point failed.\n";
    return kExitOk;
  }
  LoadOptions load;
  load.sets = args.options("--set");
  load.vars = args.options("--var");
  const std::vector<std::string> grid = args.options("--grid"), zip = args.options("--zip");
  const std::vector<std::string> measures = args.options("--measure");
  args.flag("--resume");  // resuming is what a sweep into an existing DIR does; the flag says so
  RunOptions base;
  read_execution_options(args, base);
  std::string value, out_dir;
  bool sharded = false;
  std::size_t shard = 0, shards = 1;
  if (args.option("--shard", value)) {
    parse_shard(value, shard, shards);
    sharded = true;
  }
  if (args.option("--on-error", value)) {
    if (value == "skip") base.on_error = int(OnError::Skip);
    else if (value == "abort") base.on_error = int(OnError::Abort);
    else throw config_error("--on-error expects skip or abort, got '" + value + "'");
  }
  if (!args.option("--out", out_dir) || out_dir.empty())
    throw config_error("homesight sweep needs --out DIR (the sweep directory)");
  const auto pos = args.positional();
  if (pos.size() != 1) throw config_error("homesight sweep takes one PIPELINE file (see --help)");
  const std::string path = pos[0];

  const SweepSpec spec = parse_sweep(grid, zip);
  const std::vector<SweepPoint> points = expand_sweep(spec);

  Environment env;
  load_environment(env, plugin_dirs);
  for (const auto& p : env.plugins) {
    if (p.conflict) return kExitConfig;
    if (!p.loaded) std::cerr << "warning: plugin refused: " << p.reason << "\n";
  }
  // Every point is checked, also in a shard: a bad value anywhere stops the whole sweep here.
  const std::vector<Graph> graphs = load_sweep_graphs(path, env.registry, load, spec, points);

  Json manifest = sweep_manifest(graphs.front().name, spec, points);
  manifest["sets"] = load.sets;
  manifest["vars"] = load.vars;
  manifest["measures"] = measures;
  // The table's columns: what --measure says, else the measures of the pipeline's eval.* nodes.
  // Other nodes' reports may count what they computed, which depends on what the cache already
  // held (a shard that starts cold computes more), so they are columns only when asked for.
  std::vector<std::string> table_measures = measures;
  if (table_measures.empty()) {
    for (const auto& n : graphs.front().nodes)
      if (n.type.rfind("eval.", 0) == 0) table_measures.push_back(n.name);
    if (!table_measures.empty()) table_measures.insert(table_measures.begin(), {"samples", "failed"});
  }
  manifest["table_measures"] = table_measures;
  manifest["pipeline_file"] = path;
  // The resolved configuration of every point, so that an edited pipeline file (or one of its
  // includes) is not taken for the sweep whose points finished before.
  exec::Hasher config;
  for (const Graph& g : graphs) config.add(g.resolved_yaml);
  manifest["config_digest"] = config.done().hex();
  const Json existing = read_json_file(out_dir + "/sweep.json");
  if (!existing.is_null() && manifest_identity(existing) != manifest_identity(manifest))
    throw config_error("'" + out_dir + "' holds a different sweep (its sweep.json differs in pipeline, axes, " +
                       "points, --set, --var or --measure); use another --out");
  // Sweep directories written before the digest was recorded carry none: they resume as before.
  if (!existing.is_null() && existing.contains("config_digest") && existing["config_digest"] != manifest["config_digest"])
    throw config_error("'" + out_dir + "' holds this sweep run with another configuration (the pipeline file or "
                       "an include changed since: sweep.json's config_digest differs); use another --out, or "
                       "remove the directory to run every point again");
  std::error_code ec;
  fs::create_directories(out_dir + "/points", ec);
  if (ec) throw internal_error("cannot create the sweep directory '" + out_dir + "': " + ec.message());
  if (existing.is_null()) exec::write_file_atomic(out_dir + "/sweep.json", manifest.dump(2) + "\n");

  const std::vector<std::size_t> mine =
      sharded ? shard_points(points.size(), shard, shards) : shard_points(points.size(), 0, 1);
  const bool tty = base.progress;  // a bar is drawn: the point's head line goes above it
  std::cerr << "homesight: sweep of " << points.size() << " point" << (points.size() == 1 ? "" : "s");
  if (sharded) std::cerr << "; shard " << shard << "/" << shards << " runs " << mine.size();
  std::cerr << "\n";

  std::signal(SIGINT, on_sweep_sigint);
  std::size_t ran = 0, resumed = 0, with_failures = 0, errored = 0;
  bool interrupted = false;
  auto head_of = [&](std::size_t n) {
    const SweepPoint& p = points[mine[n]];
    return "[" + std::to_string(n + 1) + "/" + std::to_string(mine.size()) + "] point " + std::to_string(p.index) +
           " " + describe_point(p);
  };
  std::vector<std::size_t> pending;  // indices into points
  std::map<std::size_t, std::size_t> position;  // point index -> n in `mine`
  for (std::size_t n = 0; n < mine.size(); ++n) {
    position[mine[n]] = n;
    if (!read_point_record(out_dir, points[mine[n]]).is_null()) {
      ++resumed;
      std::cerr << head_of(n) << ": finished before, skipped\n";
    } else {
      pending.push_back(mine[n]);
    }
  }
  RunOptions common = base;
  common.plugins = env.plugins;
  common.timing_table = false;
  common.stop = &g_sweep_stop;
  auto report = [&](std::size_t n, const Json& record) {
    const SweepPoint& p = points[mine[n]];
    exec::write_file_atomic(point_dir(out_dir, p) + "/point.json", record.dump(2) + "\n");
    ++ran;
    if (record.value("status", std::string()) == "failed_samples") ++with_failures;
    if (record.value("status", std::string()) == "error") ++errored;
    std::cerr << head_of(n) << ": " << record["status"].get<std::string>();
    if (record.contains("samples")) std::cerr << ", " << record["samples"] << " samples";
    if (record.contains("error")) std::cerr << "\n  " << record["error"].get<std::string>();
    std::cerr << "\n";
  };
  // One point on its own: its run directory is the run's.
  auto run_alone = [&](std::size_t index) {
    const SweepPoint& p = points[index];
    const std::size_t n = position[index];
    if (tty) std::cerr << head_of(n) << "\n";
    RunOptions opt = common;
    opt.out_dir = point_dir(out_dir, p);
    opt.progress_context = "point " + std::to_string(p.index) + " (" + std::to_string(n + 1) + "/" +
                           std::to_string(mine.size()) + ")";
    Json record{{"index", p.index}, {"id", p.id}, {"params", p.params_json()}};
    const auto t0 = std::chrono::steady_clock::now();
    try {
      RunSummary s = run(graphs[p.index], env.registry, opt);
      if (s.interrupted) {
        interrupted = true;  // not recorded: a re-run does this point again
        return;
      }
      record["status"] = status_of(s);
      record["samples"] = s.samples;
      record["failed"] = s.failed;
      Json cache = Json::object();
      for (const auto& np : s.profile) cache[np.node] = {{"calls", np.calls}, {"cache_hits", np.cache_hits}};
      record["nodes"] = std::move(cache);
    } catch (const Error& e) {
      record["status"] = "error";
      record["error"] = e.describe();
    }
    record["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report(n, record);
  };
  const std::vector<SweepBatch> batches = make_batches(graphs, points, pending);
  for (std::size_t b = 0; b < batches.size() && !interrupted; ++b) {
    const SweepBatch& batch = batches[b];
    if (g_sweep_stop.load()) {
      interrupted = true;
      break;
    }
    if (batch.points.size() == 1) {
      run_alone(batch.points.front());
      continue;
    }
    // The points as one run: shared stages once, forking below them.
    const std::string batch_dir = out_dir + "/batches/" + batch.id;
    std::cerr << "homesight: batch " << b + 1 << "/" << batches.size() << ": points";
    const std::size_t shown = batch.points.size() > 8 ? 3 : batch.points.size();
    for (std::size_t i = 0; i < shown; ++i) std::cerr << " " << points[batch.points[i]].index;
    if (shown < batch.points.size()) std::cerr << " ... " << points[batch.points.back()].index;
    std::cerr << " (" << batch.points.size() << ") run as one plan of " << batch.graph.nodes.size() << " nodes\n";
    RunOptions opt = common;
    opt.out_dir = batch_dir;
    opt.progress_context = "batch " + std::to_string(b + 1) + "/" + std::to_string(batches.size()) + " (" +
                           std::to_string(batch.points.size()) + " points)";
    const auto t0 = std::chrono::steady_clock::now();
    RunSummary s;
    bool whole = false;
    try {
      s = run(batch.graph, env.registry, opt);
      whole = true;
    } catch (const Error& e) {
      // Which point the error belongs to is told by running each point alone.
      std::cerr << "homesight: the batch stopped (" << e.describe() << "); its points run one by one\n";
    }
    if (whole && s.interrupted) {
      interrupted = true;
      break;
    }
    if (!whole) {
      for (std::size_t p : batch.points) {
        if (interrupted || g_sweep_stop.load()) {
          interrupted = true;
          break;
        }
        run_alone(p);
      }
      continue;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (std::size_t k = 0; k < batch.points.size(); ++k) {
      const SweepPoint& p = points[batch.points[k]];
      Json record{{"index", p.index}, {"id", p.id}, {"params", p.params_json()}};
      try {
        write_batch_point(batch, k, graphs[p.index], points, batch_dir, s, point_dir(out_dir, p), record);
      } catch (const Error& e) {
        record["status"] = "error";
        record["error"] = e.describe();
      }
      record["seconds"] = seconds;
      report(position[p.index], record);
    }
  }
  std::signal(SIGINT, SIG_DFL);

  // The table holds every point finished in this directory (all of them, unsharded).
  std::vector<Json> records(points.size()), results(points.size());
  std::size_t finished = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    records[k] = read_point_record(out_dir, points[k]);
    if (records[k].is_null()) continue;
    ++finished;
    results[k] = read_json_file(point_dir(out_dir, points[k]) + "/results.json");
  }
  write_tables(out_dir, spec, points, records, results, table_measures);
  std::cerr << "homesight: ran " << ran << ", skipped " << resumed << " finished before; " << finished << " of "
            << points.size() << " points in " << out_dir << "/table.csv" << (interrupted ? " (interrupted)" : "")
            << "\n";
  // The exit code covers this run's share of the points, also those finished before.
  for (std::size_t k : mine) {
    const std::string status = records[k].is_object() ? records[k].value("status", std::string()) : "";
    if (status == "error") errored = std::max<std::size_t>(errored, 1);
    if (status == "failed_samples") with_failures = std::max<std::size_t>(with_failures, 1);
  }
  if (errored || interrupted) return kExitFailure;
  return with_failures ? kExitSamplesFailed : kExitOk;
}

}  // namespace homesight::cli
