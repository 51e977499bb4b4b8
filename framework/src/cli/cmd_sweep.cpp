// sweep: run one pipeline over a grid of parameter values, or several pipelines' sweeps as one
// plan (`sweep A.yaml ... --and B.yaml ...`; docs/sweeps.md). Every point is validated before
// anything runs. Points with the same sources and settings run together as one merged plan
// (sweep_batch.h), so a stage two points configure alike is computed once per sample, sources
// included; points that share only their fit source have their trainable nodes fitted first in
// one plan of their own (shared fits), so that one pass over the training set serves every test
// set. Batches run one after another through the shared disk cache, which carries fitted state
// and cacheable stages from one batch to the next.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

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

// One pipeline's sweep within the plan: its points, its graphs and its directory.
struct SweepJob {
  std::string path, out_dir;
  std::string label;  // names its points in messages when the plan has several sweeps
  LoadOptions load;
  std::vector<std::string> measures, table_measures;
  SweepSpec spec;
  std::vector<SweepPoint> points;
  std::vector<Graph> graphs;
  std::vector<std::size_t> mine;                // the points of this shard
  std::map<std::size_t, std::size_t> position;  // point index -> n in `mine`
  std::size_t first_global = 0;                 // its points' offset in the plan's point list
};

// The options a sweep of the plan has of its own: PIPELINE, --grid, --zip, --set, --var,
// --measure, --out. Everything else applies to the whole plan and comes before the first --and.
SweepJob read_job(Args& args, bool first) {
  SweepJob job;
  job.load.sets = args.options("--set");
  job.load.vars = args.options("--var");
  const std::vector<std::string> grid = args.options("--grid"), zip = args.options("--zip");
  job.measures = args.options("--measure");
  if (!args.option("--out", job.out_dir) || job.out_dir.empty())
    throw config_error(std::string("homesight sweep needs --out DIR (the sweep directory)") +
                       (first ? "" : " for each pipeline after --and"));
  std::vector<std::string> pos;
  try {
    pos = args.positional();
  } catch (const Error&) {
    if (first) throw;
    throw config_error(
        "after --and only a sweep's own options may follow (PIPELINE, --grid, --zip, --set, --var, "
        "--measure, --out); --threads, --cache, --progress, --shard, --on-error and the like apply "
        "to the whole plan: give them before the first --and");
  }
  if (pos.size() != 1)
    throw config_error(first ? "homesight sweep takes one PIPELINE file before any --and (see --help)"
                             : "each --and starts with one PIPELINE file (see --help)");
  job.path = pos[0];
  job.spec = parse_sweep(grid, zip);
  job.points = expand_sweep(job.spec);
  return job;
}

// Loads and checks every point of `job`, then claims its directory (sweep.json).
// --force: a directory holding another sweep or configuration is emptied first (the cache keeps
// every stage that did not change, so only what changed is computed again).
void clear_sweep_dir(const std::string& out_dir) {
  std::error_code ec;
  for (const char* name : {"points", "batches", "table.csv", "table.md", "sweep.json"}) {
    fs::remove_all(fs::path(out_dir) / name, ec);
    if (ec) throw config_error("--force: cannot remove " + (fs::path(out_dir) / name).string() + ": " + ec.message());
  }
}

void prepare_job(SweepJob& job, const Registry& registry, bool sharded, std::size_t shard, std::size_t shards,
                 bool force) {
  // Every point is checked, also in a shard: a bad value anywhere stops the whole sweep here.
  job.graphs = load_sweep_graphs(job.path, registry, job.load, job.spec, job.points);
  Json manifest = sweep_manifest(job.graphs.front().name, job.spec, job.points);
  manifest["sets"] = job.load.sets;
  manifest["vars"] = job.load.vars;
  manifest["measures"] = job.measures;
  // The table's columns: what --measure says, else the measures of the pipeline's eval.* nodes.
  // Other nodes' reports may count what they computed, which depends on what the cache already
  // held (a shard that starts cold computes more), so they are columns only when asked for.
  job.table_measures = job.measures;
  if (job.table_measures.empty()) {
    for (const auto& n : job.graphs.front().nodes)
      if (n.type.rfind("eval.", 0) == 0) job.table_measures.push_back(n.name);
    if (!job.table_measures.empty()) job.table_measures.insert(job.table_measures.begin(), {"samples", "failed"});
  }
  manifest["table_measures"] = job.table_measures;
  manifest["pipeline_file"] = job.path;
  // The resolved configuration of every point, so that an edited pipeline file (or one of its
  // includes) is not taken for the sweep whose points finished before.
  exec::Hasher config;
  for (const Graph& g : job.graphs) config.add(g.resolved_yaml);
  manifest["config_digest"] = config.done().hex();
  const std::string& out_dir = job.out_dir;
  Json existing = read_json_file(out_dir + "/sweep.json");
  const bool other_sweep = !existing.is_null() && manifest_identity(existing) != manifest_identity(manifest);
  // Sweep directories written before the digest was recorded carry none: they resume as before.
  const bool other_config = !existing.is_null() && existing.contains("config_digest") &&
                            existing["config_digest"] != manifest["config_digest"];
  if ((other_sweep || other_config) && force) {
    std::cerr << "homesight: --force: " << out_dir << " held "
              << (other_sweep ? "another sweep" : "another configuration")
              << "; its points run again (from the cache where nothing changed)\n";
    clear_sweep_dir(out_dir);
    existing = Json();
  } else if (other_sweep) {
    throw config_error("'" + out_dir + "' holds a different sweep (its sweep.json differs in pipeline, axes, " +
                       "points, --set, --var or --measure); use another --out, or --force to replace it");
  } else if (other_config) {
    throw config_error("'" + out_dir +
                       "' holds this sweep run with another configuration (the pipeline file or "
                       "an include changed since: sweep.json's config_digest differs); use another --out, or "
                       "--force to run its points again (the cache keeps what did not change)");
  }
  std::error_code ec;
  fs::create_directories(out_dir + "/points", ec);
  if (ec) throw internal_error("cannot create the sweep directory '" + out_dir + "': " + ec.message());
  if (existing.is_null()) exec::write_file_atomic(out_dir + "/sweep.json", manifest.dump(2) + "\n");
  job.mine = sharded ? shard_points(job.points.size(), shard, shards) : shard_points(job.points.size(), 0, 1);
  for (std::size_t n = 0; n < job.mine.size(); ++n) job.position[job.mine[n]] = n;
}

}  // namespace

int cmd_sweep(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout
        << "usage: homesight sweep PIPELINE --grid NODE.PARAM=V1,V2,... [--grid ...] [--zip NODE.PARAM=...]... --out "
           "DIR\n"
           "                      [--and PIPELINE2 [--grid ...] [--zip ...] [--set ...] [--var ...] --out DIR2]...\n"
           "  --grid NODE.PARAM=V,...  an axis; the points are every combination of the grid axes (first axis\n"
           "                           slowest). Values are YAML, split at top-level commas ([1,2] is one value)\n"
           "  --zip NODE.PARAM=V,...   axes that advance together (same length), innermost\n"
           "  --out DIR                the sweep directory (required): sweep.json, points/<id>/, table.csv, table.md\n"
           "  --and PIPELINE2 ...      another sweep in the same plan, with its own axes, --set, --var, --measure\n"
           "                           and --out: points of all the sweeps that stream the same sources run as one\n"
           "                           plan, and those that share a training set have their fits made in one pass\n"
           "                           over it. The other options apply to every sweep (give them before --and)\n"
           "  --threads N              samples in parallel (the points of a batch run as one plan, batches in turn)\n"
           "  --shard I/N              run only shard I (0-based) of N: a contiguous block of the points\n"
           "  --measure NAME           a table column: NODE.KEY[.SUB...], samples, failed, or NODE (all its "
           "measures);\n"
           "                           repeatable; default: the eval.* nodes' measures (every number at depth 1-2 of\n"
           "                           their results but timings), or every node's when the pipeline has no eval node\n"
           "  --set, --var             as for `run`, applied to every point (before the point's own values)\n"
           "  --progress MODE          auto, bar, log (a line every 30 s: batch or point, phase, samples, ETA) or off\n"
           "  --on-error skip|abort    per-sample failure policy\n"
           "  --resume                 finish a sweep that was killed or interrupted (what re-running into the same\n"
           "                           DIR does anyway; each point's samples computed before come from the cache)\n"
           "  --force                  a DIR that holds another sweep or configuration (an edited pipeline) is\n"
           "                           emptied and its points run again; the cache keeps what did not change\n"
           "Every point is validated first (exit 2, nothing runs, when one is not). Finished points are\n"
           "skipped when the same sweep is run again into the same DIR (resume). Join shards with\n"
           "`homesight merge DIR...`. Exit 0 ok, 2 config error, 3 some samples failed, 1 a point failed.\n";
    return kExitOk;
  }
  std::vector<Args> more = args.split_at("--and");
  args.flag("--resume");  // resuming is what a sweep into an existing DIR does; the flag says so
  const bool force = args.flag("--force");
  RunOptions base;
  read_execution_options(args, base);
  std::string value;
  bool sharded = false;
  std::size_t shard = 0, shards = 1;
  if (args.option("--shard", value)) {
    parse_shard(value, shard, shards);
    sharded = true;
  }
  if (args.option("--on-error", value)) {
    if (value == "skip")
      base.on_error = int(OnError::Skip);
    else if (value == "abort")
      base.on_error = int(OnError::Abort);
    else
      throw config_error("--on-error expects skip or abort, got '" + value + "'");
  }
  std::vector<SweepJob> jobs;
  jobs.push_back(read_job(args, true));
  for (Args& a : more) jobs.push_back(read_job(a, false));
  for (std::size_t i = 0; i < jobs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (fs::weakly_canonical(jobs[i].out_dir) == fs::weakly_canonical(jobs[j].out_dir))
        throw config_error("two sweeps of the plan write to --out " + jobs[i].out_dir + ": give each its own");

  Environment env;
  load_environment(env, plugin_dirs);
  for (const auto& p : env.plugins) {
    if (p.conflict) return kExitConfig;
    if (!p.loaded) std::cerr << "warning: plugin refused: " << p.reason << "\n";
  }
  for (auto& job : jobs) prepare_job(job, env.registry, sharded, shard, shards, force);

  // The plan's points: every sweep's, one after another; ids carry the sweep's directory name
  // when there are several, so that batch ids and "computed_in" stay unambiguous.
  std::vector<Graph> graphs;
  std::vector<SweepPoint> points;
  std::vector<std::pair<std::size_t, std::size_t>> origin;  // plan point -> (job, point index)
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    SweepJob& job = jobs[j];
    if (jobs.size() > 1) job.label = fs::path(job.out_dir).lexically_normal().filename().string() + " ";
    if (job.label == " ") job.label = "sweep " + std::to_string(j + 1) + " ";
    job.first_global = points.size();
    for (std::size_t k = 0; k < job.points.size(); ++k) {
      SweepPoint p = job.points[k];
      if (jobs.size() > 1) p.id = job.label.substr(0, job.label.size() - 1) + "/" + p.id;
      points.push_back(std::move(p));
      graphs.push_back(job.graphs[k]);
      origin.emplace_back(j, k);
    }
  }

  std::size_t total_mine = 0;
  for (const auto& job : jobs) total_mine += job.mine.size();
  const bool tty = base.progress;  // a bar is drawn: the point's head line goes above it
  std::cerr << "homesight: sweep of " << points.size() << " point" << (points.size() == 1 ? "" : "s");
  if (jobs.size() > 1) std::cerr << " (" << jobs.size() << " sweeps)";
  if (sharded) std::cerr << "; shard " << shard << "/" << shards << " runs " << total_mine;
  std::cerr << "\n";

  std::signal(SIGINT, on_sweep_sigint);
  std::size_t ran = 0, resumed = 0, with_failures = 0, errored = 0;
  bool interrupted = false;
  auto head_of = [&](std::size_t global) {
    const auto [j, index] = origin[global];
    const SweepJob& job = jobs[j];
    const SweepPoint& p = job.points[index];
    return job.label + "[" + std::to_string(job.position.at(index) + 1) + "/" + std::to_string(job.mine.size()) +
           "] point " + std::to_string(p.index) + " " + describe_point(p);
  };
  std::vector<std::size_t> pending;  // indices into the plan's points
  for (const auto& job : jobs)
    for (std::size_t index : job.mine) {
      const std::size_t global = job.first_global + index;
      if (!read_point_record(job.out_dir, job.points[index]).is_null()) {
        ++resumed;
        std::cerr << head_of(global) << ": finished before, skipped\n";
      } else {
        pending.push_back(global);
      }
    }
  RunOptions common = base;
  common.plugins = env.plugins;
  common.timing_table = false;
  common.stop = &g_sweep_stop;
  auto dir_of = [&](std::size_t global) {
    const auto& o = origin[global];
    return point_dir(jobs[o.first].out_dir, jobs[o.first].points[o.second]);
  };
  auto report = [&](std::size_t global, const Json& record) {
    exec::write_file_atomic(dir_of(global) + "/point.json", record.dump(2) + "\n");
    ++ran;
    if (record.value("status", std::string()) == "failed_samples") ++with_failures;
    if (record.value("status", std::string()) == "error") ++errored;
    std::cerr << head_of(global) << ": " << record["status"].get<std::string>();
    if (record.contains("samples")) std::cerr << ", " << record["samples"] << " samples";
    if (record.contains("error")) std::cerr << "\n  " << record["error"].get<std::string>();
    std::cerr << "\n";
  };
  auto local_record = [&](std::size_t global) {
    const SweepPoint& p = jobs[origin[global].first].points[origin[global].second];
    return Json{{"index", p.index}, {"id", p.id}, {"params", p.params_json()}};
  };
  // One point on its own: its run directory is the run's.
  auto run_alone = [&](std::size_t global) {
    const SweepJob& job = jobs[origin[global].first];
    const SweepPoint& p = job.points[origin[global].second];
    const std::size_t n = job.position.at(p.index);
    if (tty) std::cerr << head_of(global) << "\n";
    RunOptions opt = common;
    opt.out_dir = dir_of(global);
    opt.progress_context = job.label + "point " + std::to_string(p.index) + " (" + std::to_string(n + 1) + "/" +
                           std::to_string(job.mine.size()) + ")";
    Json record = local_record(global);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      RunSummary s = run(graphs[global], env.registry, opt);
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
    report(global, record);
  };
  const std::vector<SweepBatch> batches = make_batches(graphs, points, pending);

  // Shared fits: points that learn from the same training set but run on different test sets
  // are in different batches, and each batch would stream the training set for its fits. With a
  // cache, their trainable nodes are fitted first as one plan (fit only), one pass per fit wave
  // for all of them; each batch then finds its states in the cache. Without a cache, or when a
  // training set serves one batch only, the batches fit as before.
  if (common.use_cache && !pending.empty()) {
    std::map<std::size_t, std::size_t> batch_of;  // plan point -> batch
    for (std::size_t b = 0; b < batches.size(); ++b)
      for (std::size_t p : batches[b].points) batch_of[p] = b;
    const std::vector<SweepBatch> fits = make_batches(graphs, points, pending, BatchBy::FitSource);
    for (std::size_t f = 0; f < fits.size() && !interrupted; ++f) {
      const SweepBatch& fit = fits[f];
      std::set<std::size_t> spans;
      for (std::size_t p : fit.points) spans.insert(batch_of[p]);
      bool trainable = false;
      for (const auto& n : fit.graph.nodes)
        trainable = trainable || (n.node_type && n.node_type->contract.is_trainable());
      if (spans.size() < 2 || !trainable) continue;
      const std::string dir = jobs[origin[fit.points.front()].first].out_dir + "/batches/" + fit.id;
      std::cerr << "homesight: shared fits " << f + 1 << "/" << fits.size() << ": the trainable nodes of "
                << fit.points.size() << " points (" << spans.size() << " batches) fitted as one plan of "
                << fit.graph.nodes.size() << " nodes\n";
      RunOptions opt = common;
      opt.out_dir = dir;
      opt.fit_only = true;
      opt.progress_context = "shared fits (" + std::to_string(fit.points.size()) + " points)";
      try {
        const RunSummary s = run(fit.graph, env.registry, opt);
        if (s.interrupted) interrupted = true;
      } catch (const Error& e) {
        // Each batch then fits for itself, and a failing fit is reported at its points.
        std::cerr << "homesight: the shared fits stopped (" << e.describe() << "); each batch fits its own nodes\n";
      }
    }
  }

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
    const std::string batch_dir = jobs[origin[batch.points.front()].first].out_dir + "/batches/" + batch.id;
    std::cerr << "homesight: batch " << b + 1 << "/" << batches.size() << ": points";
    const std::size_t shown = batch.points.size() > 8 ? 3 : batch.points.size();
    for (std::size_t i = 0; i < shown; ++i) std::cerr << " " << points[batch.points[i]].index;
    if (shown < batch.points.size()) std::cerr << " ... " << points[batch.points.back()].index;
    std::cerr << " (" << batch.points.size();
    std::set<std::size_t> in_jobs;
    for (std::size_t p : batch.points) in_jobs.insert(origin[p].first);
    if (in_jobs.size() > 1) std::cerr << ", of " << in_jobs.size() << " sweeps";
    std::cerr << ") run as one plan of " << batch.graph.nodes.size() << " nodes\n";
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
      const std::size_t global = batch.points[k];
      Json record = local_record(global);
      try {
        write_batch_point(batch, k, graphs[global], points, batch_dir, s, dir_of(global), record);
      } catch (const Error& e) {
        record["status"] = "error";
        record["error"] = e.describe();
      }
      record["seconds"] = seconds;
      report(global, record);
    }
  }
  std::signal(SIGINT, SIG_DFL);

  // Each sweep's table holds every point finished in its directory (all of them, unsharded).
  for (const auto& job : jobs) {
    std::vector<Json> records(job.points.size()), results(job.points.size());
    std::size_t finished = 0;
    for (std::size_t k = 0; k < job.points.size(); ++k) {
      records[k] = read_point_record(job.out_dir, job.points[k]);
      if (records[k].is_null()) continue;
      ++finished;
      results[k] = read_json_file(point_dir(job.out_dir, job.points[k]) + "/results.json");
    }
    write_tables(job.out_dir, job.spec, job.points, records, results, job.table_measures);
    if (jobs.size() > 1)
      std::cerr << "homesight: " << job.label << finished << " of " << job.points.size() << " points in " << job.out_dir
                << "/table.csv\n";
    else
      std::cerr << "homesight: ran " << ran << ", skipped " << resumed << " finished before; " << finished << " of "
                << job.points.size() << " points in " << job.out_dir << "/table.csv"
                << (interrupted ? " (interrupted)" : "") << "\n";
    // The exit code covers this run's share of the points, also those finished before.
    for (std::size_t k : job.mine) {
      const std::string status = records[k].is_object() ? records[k].value("status", std::string()) : "";
      if (status == "error") errored = std::max<std::size_t>(errored, 1);
      if (status == "failed_samples") with_failures = std::max<std::size_t>(with_failures, 1);
    }
  }
  if (jobs.size() > 1)
    std::cerr << "homesight: ran " << ran << ", skipped " << resumed << " finished before"
              << (interrupted ? " (interrupted)" : "") << "\n";
  if (errored || interrupted) return kExitFailure;
  return with_failures ? kExitSamplesFailed : kExitOk;
}

}  // namespace homesight::cli
