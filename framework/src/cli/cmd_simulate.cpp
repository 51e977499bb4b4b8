// homesight simulate: render a simulated Kinect dataset to disk. Built on the public runtime API
// only: a graph made in code (io.simulator → io.dataset_writer) run by homesight::run, so
// --threads parallelises across samples and the files are the same for any thread count.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <iostream>
#include <sstream>

#include "cli.h"
#include "homesight/error.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"

namespace homesight::cli {

namespace {

const char* kSimulateUsage = R"(usage: homesight simulate --preset {offline,online,segmentation} --out DIR [options]

Renders a simulated Kinect v1 dataset with ground truth (docs/simulator.md) in the homesight
dataset format (docs/dataset-format.md), readable with the io.dataset node.

  --preset P          offline: each object alone, 6 viewing angles, 1-4 m
                      online: a robot touring a room with the objects (a sequence)
                      segmentation: rooms with floor / wall / object / other per pixel
  --out DIR           output directory (created)
  --seed S            seed of everything random (default 1); same seed, same bytes
  --scale small|full  small (default): offline 12 objects x 6 angles x 5 views, online 8 objects
                      and 40 frames, 10 scenes; full: 52 x 6 x 70, 23 objects and 150 frames, 70 scenes
  --objects N         offline: objects; online: objects in the room; segmentation: most per scene
  --per-angle K       offline: views per viewing angle
  --frames F          online: frames; segmentation: scenes
  --threads N         samples rendered in parallel (default 1)
  --rgbd              also write colour + 16-bit depth PNGs and intrinsics.yaml
  --set NAME=VALUE    any other io.simulator parameter (sensor model, camera), repeatable;
                      see `homesight inspect io.simulator`

  --list-objects      print the object library as a Markdown table and exit
  --contact-sheet PNG render one snapshot per library object into PNG and exit

The run's own record (resolved config, profile) goes to DIR/.run.
Exit 0 ok, 2 bad arguments, 3 some samples failed, 1 otherwise.
)";

int parse_int(const std::string& option, const std::string& value, long long lo) {
  long long v = 0;
  std::size_t used = 0;
  try {
    v = std::stoll(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || value.empty())
    throw config_error(option + " expects a whole number, got '" + value + "'");
  if (v < lo) throw config_error(option + " must be at least " + std::to_string(lo) + ", got " + value);
  if (v > std::numeric_limits<int>::max()) throw config_error(option + " is too large: " + value);
  return static_cast<int>(v);
}

Json resolve_or_throw(const Registry& registry, const std::string& type, const std::string& name, const Json& given) {
  const NodeType* nt = registry.find_node(type);
  if (!nt) throw plugin_error("node type '" + type + "' is not registered (is the io plugin on the plugin path?)");
  std::vector<Diagnostic> diags;
  SourceLocation where{"homesight simulate", 0, 0};
  Json resolved = resolve_params(nt->contract, given, registry, name, {}, where, diags);
  if (!diags.empty()) throw ConfigErrors(diags);
  return resolved;
}

// source → sink, streamed by the executor.
Graph make_graph(const Registry& registry, const std::string& source_type, const Json& source_params,
                 const std::string& sink_type, const Json& sink_params, int threads) {
  Graph g;
  g.name = "simulate";
  g.file = "<homesight simulate>";
  SourceConfig s;
  s.name = "test";
  s.type = source_type;
  s.node_type = registry.find_node(source_type);
  s.params = resolve_or_throw(registry, source_type, "source", source_params);
  for (auto it = source_params.begin(); it != source_params.end(); ++it) s.explicit_params.push_back(it.key());
  g.sources.push_back(s);
  NodeConfig n;
  n.name = "writer";
  n.type = sink_type;
  n.node_type = registry.find_node(sink_type);
  n.params = resolve_or_throw(registry, sink_type, "writer", sink_params);
  for (auto it = sink_params.begin(); it != sink_params.end(); ++it) n.explicit_params.push_back(it.key());
  InputBinding in;
  in.port = "frame";
  in.from.push_back(EdgeRef{kSourceRef, "frame", {}});
  n.inputs.push_back(in);
  g.nodes.push_back(n);
  g.settings.threads = threads;
  g.settings.on_error = OnError::Abort;
  g.settings.run_source = "test";
  // JSON is YAML: the resolved config, for the run directory.
  Json doc = {
      {"pipeline", g.name},
      {"sources", {{"test", {{"type", source_type}, {"params", s.params}}}}},
      {"nodes", {{"writer", {{"type", sink_type}, {"params", n.params}, {"inputs", {{"frame", "source.frame"}}}}}}},
      {"settings", {{"threads", threads}, {"on_error", "abort"}}}};
  g.resolved_yaml = doc.dump(2) + "\n";
  return g;
}

RunSummary run_graph(const Graph& g, const Environment& env, const std::string& run_dir, int threads) {
  RunOptions opt;
  opt.out_dir = run_dir;
  opt.threads = threads;
  opt.use_cache = false;
  opt.on_error = static_cast<int>(OnError::Abort);
  opt.progress = isatty(STDERR_FILENO);
  opt.timing_table = false;
  opt.plugins = env.plugins;
  return run(g, env.registry, opt);
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int list_objects(const Environment& env) {
  const Json params = resolve_or_throw(env.registry, "io.object_library", "library", Json::object());
  auto node = env.registry.create("io.object_library");
  auto* source = dynamic_cast<SourceNode*>(node.get());
  if (!source) throw internal_error("io.object_library is not a source");
  source->configure(Params("library", params, &env.registry));
  std::cout << "| id | name | category | size d × w × h (m) | colours | texture |\n"
            << "|---:|---|---|---|---|---|\n";
  for (const SampleInfo& s : source->enumerate()) {
    const Json& m = s.meta;
    std::cout << "| " << m["id"].get<int>() << " | " << m["name"].get<std::string>() << " | "
              << m["category"].get<std::string>() << " | " << fixed(m["size"][0].get<double>(), 2) << " × "
              << fixed(m["size"][1].get<double>(), 2) << " × " << fixed(m["size"][2].get<double>(), 2) << " | "
              << m["colours"].get<std::string>() << " | " << m["texture"].get<std::string>() << " |\n";
  }
  return kExitOk;
}

}  // namespace

int cmd_simulate(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout << kSimulateUsage;
    return kExitOk;
  }
  std::string preset, out, value, contact_sheet;
  const bool list = args.flag("--list-objects");
  const bool want_sheet = args.option("--contact-sheet", contact_sheet);
  Json given = Json::object();
  int threads = 1;
  if (args.option("--preset", preset)) given["preset"] = preset;
  args.option("--out", out);
  if (args.option("--seed", value)) given["seed"] = parse_int("--seed", value, 0);
  if (args.option("--scale", value)) given["scale"] = value;
  if (args.option("--objects", value)) given["objects"] = parse_int("--objects", value, 1);
  if (args.option("--per-angle", value)) given["per_angle"] = parse_int("--per-angle", value, 1);
  if (args.option("--frames", value)) given["frames"] = parse_int("--frames", value, 1);
  if (args.option("--threads", value)) {
    threads = parse_int("--threads", value, 1);
    if (threads > kMaxThreads)
      throw config_error("--threads must be from 1 to " + std::to_string(kMaxThreads) + ", got " + value);
  }
  const bool rgbd = args.flag("--rgbd");
  for (const std::string& set : args.options("--set")) {
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0) throw config_error("--set expects NAME=VALUE, got '" + set + "'");
    given[set.substr(0, eq)] = yaml_to_json(set.substr(eq + 1), "--set " + set.substr(0, eq));
  }
  const auto rest = args.positional();
  if (!rest.empty()) throw config_error("homesight simulate takes no positional arguments, got '" + rest[0] + "'");

  Environment env;
  load_environment(env, plugin_dirs);
  for (const auto& p : env.plugins)
    if (!p.loaded) std::cerr << "warning: plugin refused: " << p.reason << "\n";
  if (list) return list_objects(env);

  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  if (want_sheet) {
    const fs::path png = fs::absolute(contact_sheet);
    // A studio shot: no colour noise (the picture stays small), the Kinect otherwise.
    Graph g = make_graph(env.registry, "io.object_library", {{"colour_noise", 0.0}}, "io.contact_sheet",
                         {{"path", png.string()}}, threads);
    const std::string run_dir =
        (fs::temp_directory_path() / ("homesight-contact-sheet-" + std::to_string(getpid()))).string();
    RunSummary s = run_graph(g, env, run_dir, threads);
    std::error_code ec;
    fs::remove_all(run_dir, ec);
    std::cout << "homesight simulate: contact sheet of " << s.samples << " objects in " << png.string() << "\n";
    return s.exit_code();
  }

  if (preset.empty()) throw config_error("homesight simulate needs --preset offline|online|segmentation (see --help)");
  if (out.empty()) throw config_error("homesight simulate needs --out DIR (see --help)");
  Graph g =
      make_graph(env.registry, "io.simulator", given, "io.dataset_writer", {{"path", out}, {"rgbd", rgbd}}, threads);
  RunSummary s = run_graph(g, env, (fs::path(out) / ".run").string(), threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Json& p = g.sources[0].params;
  std::ostringstream what;
  what << p["preset"].get<std::string>() << " (" << p["scale"].get<std::string>() << ", seed "
       << p["seed"].get<long long>() << ")";
  std::cout << "homesight simulate: " << what.str() << ": " << s.samples << " samples in " << out << ", "
            << fixed(seconds, 1) << " s (" << fixed(seconds > 0 ? s.samples / seconds : 0.0, 1) << " samples/s, "
            << threads << (threads == 1 ? " thread" : " threads") << ")" << (s.failed ? ", " : "")
            << (s.failed ? std::to_string(s.failed) + " failed" : "") << (s.interrupted ? ", interrupted" : "") << "\n";
  return s.exit_code();
}

}  // namespace homesight::cli
