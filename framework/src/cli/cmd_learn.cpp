// homesight learn: incremental learning (thesis §7.6.2). Adds the objects of a dataset to a model
// store without touching what it already knows. The store directory holds the learning pipeline
// (learn.yaml: a source reading ${dataset}, segmentation, features, and one incrementally
// learning node per feature) and one model store per such node, DIR/<node>/. Built on the public
// runtime API only; which nodes learn incrementally is read from their contracts (trainable, with
// `start_from` and `models_dir` parameters — classifiers.knn), not from their type names.
#include <unistd.h>

#include <cstdint>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cli.h"
#include "config/yaml_tree.h"
#include "homesight/error.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"

namespace homesight::cli {

namespace {

namespace fs = std::filesystem;

const char* kLearnUsage = R"(usage: homesight learn --models DIR --add DATASET [--label NAME] [options]

Incremental learning (thesis §7.6.2, docs/classifiers.md): runs DIR/learn.yaml on DATASET (a
homesight dataset directory, see docs/dataset-format.md) and adds what it shows to the model
stores DIR/<node>/ of every incrementally learning node (classifiers.knn). Model selection runs
on the new object's examples alone; every other object's model file stays byte-identical. With
an empty DIR, the stores are created from DATASET.

  --models DIR        the model store directory (created)
  --add DATASET       the dataset whose views to learn (the pipeline reads it as ${dataset})
  --label NAME        label every view NAME (a new object without ground truth)
  --pipeline FILE     the learning pipeline (default DIR/learn.yaml; copied there when missing)
  --threads N         samples in parallel (default: the pipeline's settings.threads)
  --out RUNDIR        run directory (default runs/<pipeline>-learn-<timestamp>)
  --force             replace a run of another pipeline or configuration in --out
  --set node.param=V  override a parameter (repeatable);  --var name=value  a pipeline variable
  --cache DIR | --no-cache   the output cache (default .homesight-cache)
  --progress auto|bar|log|off   progress on stderr (log: a line every 30 s)

Exit 0 ok, 2 config error (nothing learnt), 3 some samples failed, 1 otherwise.
)";

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// FNV-1a over a file's bytes: the identity of a store's manifest, which names every model and
// threshold (the object files follow from it).
std::string digest_of(const fs::path& p) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : read_text(p)) h = (h ^ c) * 1099511628211ull;
  std::ostringstream ss;
  ss << std::hex << h;
  return ss.str();
}

bool learns_incrementally(const NodeConfig& n) {
  const Contract& c = n.node_type->contract;
  return c.is_trainable() && c.find_param("start_from") && c.find_param("models_dir");
}

std::string yaml_string(const std::string& s) { return Json(s).dump(); }  // JSON strings are YAML

std::string timestamp() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return buf;
}

}  // namespace

int cmd_learn(Args& args, const std::vector<std::string>& plugin_dirs) {
  if (args.help()) {
    std::cout << kLearnUsage;
    return kExitOk;
  }
  std::string models, dataset, label, pipeline, value;
  if (!args.option("--models", models)) throw config_error("homesight learn needs --models DIR (see --help)");
  if (!args.option("--add", dataset)) throw config_error("homesight learn needs --add DATASET (see --help)");
  if (args.option("--label", label)) {
    // The label names the object in every model file and result: it must be a usable name.
    if (label.find_first_not_of(" \t\r\n") == std::string::npos)
      throw config_error("--label must name the object, not be empty");
    if (config::invalid_utf8_at(label) != std::string::npos)
      throw config_error("--label " + config::utf8_safe(label) + ": not valid UTF-8 text");
  }
  const bool pipeline_given = args.option("--pipeline", pipeline);
  RunOptions opt;
  read_execution_options(args, opt);
  args.option("--out", opt.out_dir);
  const bool force = args.flag("--force");
  LoadOptions load;
  load.sets = args.options("--set");
  load.vars = args.options("--var");
  if (!args.positional().empty()) throw config_error("homesight learn takes no positional arguments (see --help)");

  const fs::path dir = fs::absolute(models);
  const fs::path stored_pipeline = dir / "learn.yaml";
  if (!pipeline_given) {
    if (!fs::exists(stored_pipeline))
      throw config_error(stored_pipeline.string() + ": missing; give the learning pipeline once with --pipeline FILE " +
                         "(docs/classifiers.md, \"homesight learn\")");
    pipeline = stored_pipeline.string();
  }
  if (!fs::is_directory(dataset)) throw config_error("--add " + dataset + ": no such dataset directory");
  load.vars.push_back("dataset=" + fs::absolute(dataset).string());
  load.vars.push_back("models=" + dir.string());

  Environment env;
  load_environment(env, plugin_dirs);
  for (const auto& rec : env.plugins)
    if (rec.conflict) return kExitConfig;

  // Which nodes learn incrementally; each gets its store DIR/<node> (started from when it exists),
  // the label, and the store's digest — the state cache keys on parameters, so a store changed
  // since a cached state was made must change a parameter.
  std::vector<std::string> learners;
  const Graph probe_nodes = load_graph(pipeline, env.registry, load);
  std::map<std::string, std::vector<InputBinding>> probe_inputs;
  for (const auto& n : probe_nodes.nodes)
    if (learns_incrementally(n)) {
      learners.push_back(n.name);
      probe_inputs[n.name] = n.inputs;
    }
  if (learners.empty())
    throw config_error(pipeline +
                       ": no node learns incrementally (a trainable node with start_from and models_dir "
                       "parameters, such as classifiers.knn)");
  for (const auto& n : learners) {
    const fs::path store = dir / n;
    // The manifest records how the histograms were made: the node feeding `histograms`.
    for (const auto& in : probe_inputs[n])
      if (in.port == "histograms" && in.from.size() == 1 && in.from[0].node != kSourceRef) {
        const NodeConfig* f = probe_nodes.find_node(in.from[0].node);
        if (f)
          load.sets.push_back(n +
                              ".feature_source=" + yaml_string(Json{{"type", f->type}, {"params", f->params}}.dump()));
      }
    load.sets.push_back(n + ".models_dir=" + yaml_string(store.string()));
    const bool exists = fs::exists(store / "manifest.json");
    load.sets.push_back(n + ".start_from=" + yaml_string(exists ? store.string() : ""));
    if (exists) load.sets.push_back(n + ".store_digest=" + yaml_string(digest_of(store / "manifest.json")));
    if (!label.empty()) load.sets.push_back(n + ".label=" + yaml_string(label));
  }
  const Graph g = load_graph(pipeline, env.registry, load);
  claim_run_dir(opt.out_dir, g, force);
  if (opt.out_dir.empty()) opt.out_dir = "runs/" + g.name + "-learn-" + timestamp();
  opt.plugins = env.plugins;
  fs::create_directories(dir);
  RunSummary s;
  try {
    s = run(g, env.registry, opt);
  } catch (const Error& e) {
    // An error a plugin threw carries the plugin's copy of the destructor, which is gone once
    // `env` unloads the plugins on the way out: rethrow a copy made here.
    throw Error(e);
  }

  if (pipeline_given && !fs::exists(stored_pipeline)) fs::copy_file(pipeline, stored_pipeline);
  for (const auto& n : learners) {
    std::cout << n << ": " << (dir / n).string();
    const Json& r = s.results["nodes"].contains(n) ? s.results["nodes"][n] : Json();
    if (r.is_object() && r.contains("objects") && r.contains("models"))
      std::cout << " (" << r["objects"].size() << " objects, " << r["models"].dump() << " models)";
    std::cout << "\n";
  }
  std::cerr << "homesight: learnt from " << dataset << "; run directory " << s.out_dir << "\n";
  return s.exit_code();
}

}  // namespace homesight::cli
