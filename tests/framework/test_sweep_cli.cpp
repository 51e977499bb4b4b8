// `homesight sweep` and `homesight merge` end to end with the test plugin: shared stages come
// from the cache (counted in each point's profile), resuming skips finished points, and shards
// run as separate processes at the same time merge into the unsharded table, byte for byte.
#include <cstdlib>
#include <filesystem>
#include <map>

#include "homesight/json.h"
#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

// counter → feat (cacheable, the "feature") → model (trainable, cacheable) → met (the metric) → out.
const char* kPipeline = R"(pipeline: sweep_test
sources:
  train: {type: test.counter, params: {count: 4}}
  test: {type: test.counter, params: {count: 6}}
nodes:
  feat: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  model: {type: test.mean_model, inputs: {x: feat.y}}
  met: {type: test.metric_user, inputs: {x: model.y}}
  fail: {type: test.fail_on, inputs: {x: met.y}}
  out: {type: test.collect, inputs: {x: fail.y}}
)";

std::vector<std::string> cli(std::vector<std::string> args) {
  args.insert(args.begin(), {"--plugin-path", test::test_plugin_dir()});
  return args;
}

// Each point's profile by node: {calls, cache_hits} (and the trained state's origin, and the
// point that computed a node shared with it).
Json profile_of(const std::string& point_dir) {
  Json out = Json::object();
  for (const auto& row : Json::parse(test::read_file(point_dir + "/profile.json"))) {
    out[row["node"].get<std::string>()] = {{"calls", row["calls"]}, {"cache_hits", row["cache_hits"]}};
    if (row.contains("state")) out[row["node"].get<std::string>()]["state"] = row["state"];
    if (row.contains("computed_in")) out[row["node"].get<std::string>()]["computed_in"] = row["computed_in"];
  }
  return out;
}

std::vector<std::string> point_dirs(const std::string& sweep) {
  std::vector<std::string> out;
  if (!fs::exists(sweep + "/points")) return out;
  for (const auto& e : fs::directory_iterator(sweep + "/points")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

TEST_CASE("sweeping the metric reuses the cached features and trained state; sweeping features does not") {
  test::TempDir dir("homesight-sweep");
  test::write_file(dir / "p.yaml", kPipeline);
  const auto r = test::run_cli(cli({"sweep", dir / "p.yaml", "--grid", "feat.factor=2,3", "--grid",
                                    "met.metric=absolute,squared", "--out", dir / "S", "--cache", dir / "cache"}));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto dirs = point_dirs(dir / "S");
  REQUIRE(dirs.size() == 4);
  // Points in order: (2, absolute), (2, squared), (3, absolute), (3, squared).
  const Json p0 = profile_of(dirs[0]), p1 = profile_of(dirs[1]), p2 = profile_of(dirs[2]), p3 = profile_of(dirs[3]);
  // Point 0 computes everything: 4 training + 6 test samples through feat, 6 through the model.
  CHECK(p0["feat"]["calls"] == 10);
  CHECK(p0["feat"]["cache_hits"] == 0);
  CHECK(p0["model"]["state"] == "fit");
  CHECK(p0["met"]["calls"] == 6);
  // Point 1 only changes the metric: it ran in one plan with point 0 and shares its feature, its
  // model and its source; their calls are counted at point 0.
  CHECK(p1["feat"]["calls"] == 0);
  CHECK(p1["feat"]["computed_in"] == fs::path(dirs[0]).filename().string());
  CHECK(p1["model"]["calls"] == 0);
  CHECK(p1["model"]["state"] == "fit");  // the one model, fitted once
  CHECK(p1["met"]["calls"] == 6);
  CHECK(p1["test"]["calls"] == 0);  // the source is read once for both
  // Point 2 changes the feature: its own feature and model, fitted on it.
  CHECK(p2["feat"]["calls"] == 10);
  CHECK(p2["model"]["state"] == "fit");
  // Point 3 shares point 2's.
  CHECK(p3["feat"]["calls"] == 0);
  CHECK(p3["model"]["calls"] == 0);
  CHECK(p3["met"]["calls"] == 6);

  // A later sweep of one more point reads the model's outputs and state from the cache.
  const auto more = test::run_cli(
      cli({"sweep", dir / "p.yaml", "--grid", "met.metric=squared", "--out", dir / "S2", "--cache", dir / "cache"}));
  REQUIRE(more.exit_code == 0);
  const Json q0 = profile_of(point_dirs(dir / "S2")[0]);
  CHECK(q0["feat"]["calls"] == 0);
  CHECK(q0["model"]["cache_hits"] == 6);
  CHECK(q0["model"]["state"] == "cache");

  // The table: rows = points, columns = parameters and measures. mean of 2*[0..3] = 3, so the
  // test values 2*i - 3 are -3, -1, 1, 3, 5, 7.
  const std::string csv = test::read_file(dir / "S/table.csv");
  CHECK(csv ==
        "point,feat.factor,met.metric,status,samples,failed,model.mean,model.fits,out.count,out.sum\n"
        "0,2,absolute,ok,6,0,3.0,1,6,20.0\n"
        "1,2,squared,ok,6,0,3.0,1,6,94.0\n"
        "2,3,absolute,ok,6,0,4.5,1,6,30.0\n"
        "3,3,squared,ok,6,0,4.5,1,6,211.5\n");
  CHECK(test::read_file(dir / "S/table.md").find("| point | feat.factor | met.metric | status |") == 0);
  const Json manifest = Json::parse(test::read_file(dir / "S/sweep.json"));
  CHECK(manifest["points"].size() == 4);
  CHECK(manifest["points"][3]["params"] == Json{{"feat.factor", 3}, {"met.metric", "squared"}});
}

namespace {

// render (the source) -> segment -> model (trainable) -> met (metric) -> post (a factor) -> out:
// the two swept parameters are below segmentation and the model.
const char* kSharing = R"(pipeline: sharing_test
sources:
  train: {type: test.counter, params: {count: 4}}
  test: {type: test.counter, params: {count: 6}}
nodes:
  segment: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}, cache: false}
  model: {type: test.mean_model, inputs: {x: segment.y}}
  met: {type: test.metric_user, inputs: {x: model.y}}
  post: {type: test.scale, inputs: {x: met.y}}
  out: {type: test.collect, inputs: {x: post.y}}
)";

Json batch_profile(const std::string& sweep) {
  REQUIRE(fs::exists(sweep + "/batches"));
  std::vector<std::string> batches;
  for (const auto& e : fs::directory_iterator(sweep + "/batches")) batches.push_back(e.path().string());
  REQUIRE(batches.size() == 1);
  return profile_of(batches.front());
}

}  // namespace

TEST_CASE("a 2 x 2 grid below segmentation renders and segments each frame once and fits once") {
  test::TempDir dir("homesight-sweep");
  test::write_file(dir / "p.yaml", kSharing);
  // No disk cache: the sharing is the plan's, not the cache's.
  const auto r = test::run_cli(cli({"sweep", dir / "p.yaml", "--grid", "met.metric=absolute,squared", "--grid",
                                    "post.factor=1,3", "--out", dir / "S", "--no-cache", "--threads", "2"}));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // The one run of the four points: 4 training and 6 test frames rendered once each, segmented
  // once each (4 while fitting, 6 in the run), one model fitted, two metrics, four factors.
  const Json b = batch_profile(dir / "S");
  CHECK(b["train"]["calls"] == 4);
  CHECK(b["test"]["calls"] == 6);
  CHECK(b["segment"]["calls"] == 10);
  CHECK(b["segment"]["cache_hits"] == 0);
  CHECK(b["model"]["state"] == "fit");
  CHECK(b.size() == 2 + 2 + 2 + 4 + 4);  // sources, segment and model, met x 2, post x 4, out x 4
  // Summed over the points' profiles, each unit's calls are the batch's: counted once.
  const auto dirs = point_dirs(dir / "S");
  REQUIRE(dirs.size() == 4);
  std::size_t train = 0, segment = 0, met = 0, post = 0, fits = 0;
  for (const auto& d : dirs) {
    const Json p = profile_of(d);
    train += p["train"]["calls"].get<std::size_t>();
    segment += p["segment"]["calls"].get<std::size_t>();
    met += p["met"]["calls"].get<std::size_t>();
    post += p["post"]["calls"].get<std::size_t>();
    if (p["model"]["calls"].get<std::size_t>() > 0) ++fits;
  }
  CHECK(train == 4);
  CHECK(segment == 10);
  CHECK(met == 2 * 6);
  CHECK(post == 4 * 6);
  CHECK(fits == 1);

  // Each point's results are those of the point run on its own.
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const Json point = Json::parse(test::read_file(dirs[k] + "/results.json"));
    const char* metric = k < 2 ? "absolute" : "squared";
    const char* factor = k % 2 ? "3" : "1";
    const std::string alone = dir / ("alone" + std::to_string(k));
    const auto a = test::run_cli(cli({"run", dir / "p.yaml", "--set", std::string("met.metric=") + metric, "--set",
                                      std::string("post.factor=") + factor, "--out", alone, "--no-cache"}));
    REQUIRE(a.exit_code == 0);
    const Json own = Json::parse(test::read_file(alone + "/results.json"));
    CHECK(point["nodes"] == own["nodes"]);
    CHECK(point["samples"] == own["samples"]);
    CHECK(test::read_file(dirs[k] + "/config.resolved.yaml") == test::read_file(alone + "/config.resolved.yaml"));
  }
}

namespace {

// Every run directory under a sweep's batches/ (shared fits "f...", batches "b...").
std::map<std::string, Json> batch_profiles(const std::string& sweep) {
  std::map<std::string, Json> out;
  if (!fs::exists(sweep + "/batches")) return out;
  for (const auto& e : fs::directory_iterator(sweep + "/batches"))
    out[e.path().filename().string()] = profile_of(e.path().string());
  return out;
}

}  // namespace

TEST_CASE("sweeps of several pipelines run as one plan: one training pass, shared test sets") {
  test::TempDir dir("homesight-sweep");
  test::write_file(dir / "a.yaml", kSharing);
  // B: another pipeline on the same sources (its own post-processing); C: the same training set
  // and model, another test set.
  auto edited = [](std::string text, const std::vector<std::pair<std::string, std::string>>& edits) {
    for (const auto& [from, to] : edits) {
      const auto at = text.find(from);
      REQUIRE(at != std::string::npos);
      text.replace(at, from.size(), to);
    }
    return text;
  };
  const std::string b = edited(
      kSharing, {{"sharing_test", "sharing_b"}, {"inputs: {x: met.y}}", "inputs: {x: met.y}, params: {factor: 5}}"}});
  const std::string c = edited(kSharing, {{"sharing_test", "sharing_c"}, {"count: 6", "count: 3"}});
  test::write_file(dir / "b.yaml", b);
  test::write_file(dir / "c.yaml", c);
  const auto r = test::run_cli(cli({"sweep",     dir / "a.yaml",
                                    "--grid",    "met.metric=absolute,squared",
                                    "--out",     dir / "A",
                                    "--cache",   dir / "cache",
                                    "--threads", "2",
                                    "--and",     dir / "b.yaml",
                                    "--out",     dir / "B",
                                    "--and",     dir / "c.yaml",
                                    "--set",     "met.metric=squared",
                                    "--out",     dir / "C"}));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("(3 sweeps)") != std::string::npos);
  CHECK(r.err.find("of 2 sweeps") != std::string::npos);  // A's two points and B's in one plan
  // The model of all four points is fitted once, in the shared fits, on one pass over train.
  const auto runs = batch_profiles(dir / "A");
  REQUIRE(runs.size() == 2);
  std::size_t train_calls = 0, fitted = 0;
  for (const auto& [name, profile] : runs) {
    train_calls += profile["train"]["calls"].get<std::size_t>();
    if (name[0] == 'f') {
      CHECK(profile["model"]["state"] == "fit");
      CHECK(profile["train"]["calls"] == 4);
      CHECK(profile["test"]["calls"] == 0);  // fit only: no test sample is read
      ++fitted;
    } else {
      CHECK(profile["model"]["state"] == "cache");
      CHECK(profile["test"]["calls"] == 6);  // A's points and B's read test once
    }
  }
  CHECK(fitted == 1);
  CHECK(train_calls == 4);
  const auto c_points = point_dirs(dir / "C");
  REQUIRE(c_points.size() == 1);
  const Json pc = profile_of(c_points[0]);
  CHECK(pc["model"]["state"] == "cache");
  CHECK(pc["train"]["calls"] == 0);
  CHECK(pc["test"]["calls"] == 3);
  // Every sweep keeps its own table, and each point's results are those of its pipeline alone.
  for (const char* sweep : {"A", "B", "C"}) CHECK(fs::exists(dir / (std::string(sweep) + "/table.csv")));
  const auto b_points = point_dirs(dir / "B");
  REQUIRE(b_points.size() == 1);
  const auto alone = test::run_cli(cli({"run", dir / "b.yaml", "--out", dir / "alone", "--no-cache"}));
  REQUIRE(alone.exit_code == 0);
  // (The test model's `fits` counts fits made in the run: 0 where its state came from the cache.)
  const Json in_plan = Json::parse(test::read_file(b_points[0] + "/results.json"))["nodes"];
  const Json on_its_own = Json::parse(test::read_file(dir / "alone/results.json"))["nodes"];
  CHECK(in_plan["out"] == on_its_own["out"]);
  CHECK(in_plan["model"]["mean"] == on_its_own["model"]["mean"]);
  // A re-run of the same plan finds every point finished.
  const auto again =
      test::run_cli(cli({"sweep", dir / "a.yaml", "--grid", "met.metric=absolute,squared", "--out", dir / "A",
                         "--cache", dir / "cache", "--and", dir / "b.yaml", "--out", dir / "B", "--and", dir / "c.yaml",
                         "--set", "met.metric=squared", "--out", dir / "C"}));
  CHECK(again.exit_code == 0);
  CHECK(again.err.find("ran 0, skipped 4") != std::string::npos);
}

TEST_CASE("options of the whole plan come before --and; each sweep needs its own --out") {
  test::TempDir dir("homesight-sweep");
  test::write_file(dir / "a.yaml", kSharing);
  const auto late = test::run_cli(cli(
      {"sweep", dir / "a.yaml", "--out", dir / "A", "--and", dir / "a.yaml", "--out", dir / "B", "--threads", "2"}));
  CHECK(late.exit_code == 2);
  CHECK(late.err.find("give them before the first --and") != std::string::npos);
  const auto same =
      test::run_cli(cli({"sweep", dir / "a.yaml", "--out", dir / "A", "--and", dir / "a.yaml", "--out", dir / "A"}));
  CHECK(same.exit_code == 2);
  CHECK(same.err.find("give each its own") != std::string::npos);
  const auto none = test::run_cli(cli({"sweep", dir / "a.yaml", "--out", dir / "A", "--and", dir / "a.yaml"}));
  CHECK(none.exit_code == 2);
  CHECK(none.err.find("for each pipeline after --and") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "A/sweep.json"));  // nothing ran
}

TEST_CASE("a re-run resumes: finished points are skipped, the rest run, the table is the same") {
  test::TempDir dir("homesight-sweep");
  test::write_file(dir / "p.yaml", kPipeline);
  // The measures that do not count what was computed (model.fits does: the rerun point reads the
  // model from the cache, where in the first run it shared the fit of point 0).
  const std::vector<std::string> args = cli({"sweep",     dir / "p.yaml",
                                             "--grid",    "met.metric=absolute,squared",
                                             "--zip",     "fail.sample=s0001,none",
                                             "--zip",     "feat.factor=1,2",
                                             "--measure", "samples",
                                             "--measure", "failed",
                                             "--measure", "model.mean",
                                             "--measure", "out",
                                             "--out",     dir / "S",
                                             "--cache",   dir / "cache"});
  const auto first = test::run_cli(args);
  INFO(first.err);
  CHECK(first.exit_code == 3);  // fail.sample=s0001 makes one sample fail in two points
  const std::string table = test::read_file(dir / "S/table.csv");
  CHECK(table.find("0,absolute,s0001,1,failed_samples,6,1,") != std::string::npos);
  CHECK(table.find("1,absolute,none,2,ok,6,0,") != std::string::npos);
  const auto dirs = point_dirs(dir / "S");
  REQUIRE(dirs.size() == 4);
  fs::remove(dirs[2] + "/point.json");  // as if the sweep had been stopped while running point 2
  const auto again = test::run_cli(args);
  CHECK(again.exit_code == 3);
  CHECK(again.err.find("ran 1, skipped 3 finished before") != std::string::npos);
  CHECK(again.err.find("point 2 met.metric=squared fail.sample=s0001 feat.factor=1: failed_samples") !=
        std::string::npos);
  CHECK(test::read_file(dir / "S/table.csv") == table);

  // Another sweep into the same directory is refused before anything runs.
  const auto other = test::run_cli(cli({"sweep", dir / "p.yaml", "--grid", "met.metric=absolute", "--out", dir / "S"}));
  CHECK(other.exit_code == 2);
  CHECK(other.err.find("holds a different sweep") != std::string::npos);

  // The same sweep of an edited pipeline file is refused too: its finished points came from the
  // old configuration.
  std::string edited = kPipeline;
  edited.replace(edited.find("count: 6"), 8, "count: 5");
  test::write_file(dir / "p.yaml", edited);
  const auto changed = test::run_cli(args);
  CHECK(changed.exit_code == 2);
  CHECK(changed.err.find("config_digest differs") != std::string::npos);
  CHECK(test::read_file(dir / "S/table.csv") == table);

  // --force replaces it: every point runs again, on its 5 test samples now.
  std::vector<std::string> forced = args;
  forced.push_back("--force");
  const auto replaced = test::run_cli(forced);
  CHECK(replaced.exit_code == 3);
  CHECK(replaced.err.find("--force: ") != std::string::npos);
  CHECK(replaced.err.find("ran 4, skipped 0") != std::string::npos);
  CHECK(test::read_file(dir / "S/table.csv") != table);
  CHECK(Json::parse(test::read_file(point_dirs(dir / "S")[0] + "/results.json"))["samples"] == 5);
}

TEST_CASE("an invalid point stops the sweep before anything runs") {
  test::TempDir dir("homesight-sweep");
  test::write_file(dir / "p.yaml", kPipeline);
  const auto r = test::run_cli(cli({"sweep", dir / "p.yaml", "--grid", "met.metric=absolute,squard", "--grid",
                                    "feat.factr=1", "--shard", "0/2", "--out", dir / "S"}));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--grid met.metric=absolute,squard: error: parameter 'metric' of test.metric_user: no "
                   "test_metric component named \"squard\" (did you mean 'squared'?)") != std::string::npos);
  CHECK(r.err.find("--grid feat.factr=1: error: node 'feat' (test.scale) has no parameter 'factr' (did you mean "
                   "'factor'?)") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "S"));
  const auto no_out = test::run_cli(cli({"sweep", dir / "p.yaml", "--grid", "met.metric=absolute"}));
  CHECK(no_out.exit_code == 2);
  CHECK(no_out.err.find("needs --out DIR") != std::string::npos);
}

TEST_CASE("shards run as concurrent processes and merge into exactly the unsharded table") {
  test::TempDir dir("homesight-sweep");
  test::write_file(dir / "p.yaml", kPipeline);
  const std::vector<std::string> axes{"--grid", "feat.factor=1,2,3",     "--grid", "met.metric=absolute,squared",
                                      "--zip",  "fail.sample=none,s0002"};
  auto sweep_args = [&](const std::string& out, const std::string& cache) {
    std::vector<std::string> a{"sweep", dir / "p.yaml"};
    a.insert(a.end(), axes.begin(), axes.end());
    a.insert(a.end(), {"--out", out, "--cache", cache, "--threads", "2"});
    return cli(a);
  };
  const auto whole = test::run_cli(sweep_args(dir / "whole", dir / "cache-whole"));
  INFO(whole.err);
  REQUIRE(whole.exit_code == 3);  // the s0002 points have a failed sample
  REQUIRE(point_dirs(dir / "whole").size() == 12);

  // Three shards at once, as a job array would start them, sharing one cache directory.
  const int shards = 3;
  std::string script;
  for (int s = 0; s < shards; ++s) {
    std::vector<std::string> a = sweep_args(dir / ("shard" + std::to_string(s)), dir / "cache-shared");
    a.insert(a.end(), {"--shard", std::to_string(s) + "/" + std::to_string(shards)});
    std::string cmd = quote(test::binary_dir() + "/bin/homesight");
    for (const auto& x : a) cmd += " " + quote(x);
    script +=
        cmd + " >" + quote(dir / ("shard" + std::to_string(s) + ".log")) + " 2>&1 & p" + std::to_string(s) + "=$!\n";
  }
  // Every shard has a point with a failed sample: each exits 3.
  script += "rc=0\nfor p in $p0 $p1 $p2; do wait $p; c=$?; [ $c -eq 3 ] || rc=1; done\nexit $rc\n";
  test::write_file(dir / "shards.sh", script);
  const int status = std::system(("sh " + quote(dir / "shards.sh")).c_str());
  const std::string logs =
      test::read_file(dir / "shard0.log") + test::read_file(dir / "shard1.log") + test::read_file(dir / "shard2.log");
  INFO(logs);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  for (int s = 0; s < shards; ++s) CHECK(point_dirs(dir / ("shard" + std::to_string(s))).size() == 4);

  // Merging only some shards names what is missing and writes nothing.
  const auto partial = test::run_cli(cli({"merge", dir / "shard0", dir / "shard2", "--out", dir / "merged"}));
  CHECK(partial.exit_code == 1);
  CHECK(partial.err.find("4 of 12 points are not finished in any of the directories") != std::string::npos);
  CHECK(partial.err.find("point 4 feat.factor=2 met.metric=absolute fail.sample=none") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "merged/table.csv"));

  const auto merged =
      test::run_cli(cli({"merge", dir / "shard2", dir / "shard0", dir / "shard1", "--out", dir / "merged"}));
  INFO(merged.err);
  REQUIRE(merged.exit_code == 0);
  const std::string table = test::read_file(dir / "whole/table.csv");
  CHECK(table.find("11,3,squared,s0002,failed_samples,6,1,") != std::string::npos);
  CHECK(test::read_file(dir / "merged/table.csv") == table);
  CHECK(test::read_file(dir / "merged/table.md") == test::read_file(dir / "whole/table.md"));

  // A directory of another sweep is refused.
  test::write_file(dir / "q.yaml", kPipeline);
  REQUIRE(test::run_cli(cli({"sweep", dir / "q.yaml", "--grid", "met.metric=absolute", "--out", dir / "other",
                             "--cache", dir / "cache-shared"}))
              .exit_code == 0);
  const auto mixed = test::run_cli(cli({"merge", dir / "shard0", dir / "other", "--out", dir / "merged2"}));
  CHECK(mixed.exit_code == 2);
  CHECK(mixed.err.find("holds a different sweep") != std::string::npos);
}

TEST_CASE("a point that fails as a whole is recorded as an error; the others still run") {
  test::TempDir dir("homesight-sweep");
  test::write_file(dir / "p.yaml", kPipeline);
  const auto r = test::run_cli(cli({"sweep", dir / "p.yaml", "--grid", "fail.sample=s0001,none", "--on-error", "abort",
                                    "--out", dir / "S", "--cache", dir / "cache"}));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("point 0 fail.sample=s0001: error") != std::string::npos);
  CHECK(r.err.find("test.fail_on fails on purpose") != std::string::npos);
  const std::string csv = test::read_file(dir / "S/table.csv");
  CHECK(csv.find("0,s0001,error,,,") != std::string::npos);
  CHECK(csv.find("1,none,ok,6,0,") != std::string::npos);
  const auto dirs = point_dirs(dir / "S");
  REQUIRE(dirs.size() == 2);
  const Json record = Json::parse(test::read_file(dirs[0] + "/point.json"));
  CHECK(record["status"] == "error");
  CHECK(record["error"].get<std::string>().find("fails on purpose") != std::string::npos);
}
