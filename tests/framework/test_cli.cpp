// The homesight command line: inspect, plugins, help and exit codes.
#include <filesystem>

#include "test_support.h"

using namespace homesight;

static std::vector<std::string> with_test_plugins(std::vector<std::string> args) {
  args.insert(args.begin(), {"--plugin-path", test::test_plugin_dir()});
  return args;
}

TEST_CASE("inspect --json lists nodes and components with the documented keys") {
  auto r = test::run_cli(with_test_plugins({"inspect", "--json"}));
  REQUIRE(r.exit_code == 0);
  Json all = Json::parse(r.out);
  const Json* scale = nullptr;
  const Json* comp = nullptr;
  for (const auto& e : all) {
    if (e["type"] == "test.scale") scale = &e;
    if (e["kind"] == "component" && e["type"] == "test_metric/squared") comp = &e;
  }
  REQUIRE(scale);
  REQUIRE(comp);
  CHECK((*scale)["kind"] == "node");
  CHECK((*scale)["plugin"] == "testnodes");
  CHECK((*scale)["inputs"][0] ==
        Json{{"name", "x"}, {"type", "Number"}, {"optional", false}, {"multiple", false}, {"doc", "input"}});
  const Json& factor = (*scale)["params"][0];
  CHECK(factor["name"] == "factor");
  CHECK(factor["type"] == "float");
  CHECK(factor["default"] == 1.0);
  CHECK(factor["min"] == -1000.0);
  CHECK(factor["max"] == 1000.0);
  const Json& mode = (*scale)["params"][1];
  CHECK(mode["type"] == "enum");
  CHECK(mode["choices"] == Json::array({"linear", "square"}));
  CHECK_FALSE(mode.contains("unit"));  // absent keys are omitted
}

TEST_CASE("inspect TYPE prints ports and parameters; --yaml prints a stanza with every default") {
  auto r = test::run_cli(with_test_plugins({"inspect", "test.metric_user"}));
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("metric : component:test_metric = absolute") != std::string::npos);
  auto y = test::run_cli(with_test_plugins({"inspect", "test.scale", "--yaml"}));
  REQUIRE(y.exit_code == 0);
  CHECK(y.out.find("type: test.scale") != std::string::npos);
  CHECK(y.out.find("factor: 1.0") != std::string::npos);
  CHECK(y.out.find("mode: linear") != std::string::npos);
  auto bad = test::run_cli(with_test_plugins({"inspect", "test.scael"}));
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("did you mean 'test.scale'?") != std::string::npos);
}

TEST_CASE("plugins lists what was loaded and what was refused, with the reason") {
  auto r = test::run_cli({"--plugin-path", test::test_plugin_dir() + "/bad", "plugins"});
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("refused  " + test::test_plugin("wrong_abi")) != std::string::npos);
  CHECK(r.out.find("ABI 999") != std::string::npos);
  auto j = test::run_cli({"--plugin-path", test::test_plugin_dir(), "plugins", "--json"});
  Json list = Json::parse(j.out);
  bool found = false;
  for (const auto& p : list) found |= p["name"] == "testnodes" && p["loaded"] == true;
  CHECK(found);
}

TEST_CASE("--plugin-path after the command and $HOMESIGHT_PLUGIN_PATH both work") {
  auto a = test::run_cli({"inspect", "test.noop", "--plugin-path", test::test_plugin_dir()});
  CHECK(a.exit_code == 0);
  auto b = test::run_cli({"inspect", "test.noop"}, "HOMESIGHT_PLUGIN_PATH='" + test::test_plugin_dir() + "'");
  CHECK(b.exit_code == 0);
}

TEST_CASE("every subcommand has --help; unknown commands and options are config errors") {
  for (const char* cmd : {"run", "validate", "inspect", "graph", "plugins", "simulate"}) {
    auto r = test::run_cli({cmd, "--help"});
    CHECK_MESSAGE(r.exit_code == 0, cmd);
    CHECK_MESSAGE(r.out.find("usage: homesight") != std::string::npos, cmd);
  }
  auto u = test::run_cli({"rnu"});
  CHECK(u.exit_code == 2);
  CHECK(u.err.find("did you mean 'run'?") != std::string::npos);
  auto o = test::run_cli({"inspect", "--bogus"});
  CHECK(o.exit_code == 2);
}

TEST_CASE("an error thrown by a plugin's fit is reported, and the CLI exits cleanly after unloading it") {
  test::TempDir tmp("homesight-cli-fit-error");
  test::write_file(tmp / "p.yaml", R"(pipeline: fit_error
sources:
  data: {type: test.counter, params: {count: 4}}
nodes:
  model: {type: test.mean_model, params: {fail_fit: true}, inputs: {x: source.value}}
settings: {fit_source: data, run_source: data}
)");
  auto r = test::run_cli({"run", tmp / "p.yaml", "--out", tmp / "run", "--plugin-path", test::test_plugin_dir()});
  INFO(r.err);
  // An exit code, not a signal (a segfault would be 139 from the shell, or -1): the Error's
  // vtable must not live in the plugin unloaded before the error is destroyed.
  CHECK(r.exit_code > 0);
  CHECK(r.exit_code < 128);
  CHECK(r.err.find("fit failed on purpose") != std::string::npos);
}

TEST_CASE("--threads out of range or not a number is a config error, not an abort") {
  test::TempDir tmp("homesight-cli-threads");
  test::write_file(tmp / "p.yaml", "pipeline: p\nsources:\n  test: {type: test.counter, params: {count: 2}}\n");
  for (const char* bad : {"100000", "0", "-3", "2x", "99999999999999999999"}) {
    auto r = test::run_cli({"run", tmp / "p.yaml", "--out", tmp / "run", "--threads", bad, "--no-cache",
                            "--plugin-path", test::test_plugin_dir()});
    INFO(bad << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--threads") != std::string::npos);
  }
  test::write_file(tmp / "q.yaml",
                   "pipeline: q\nsources:\n  test: {type: test.counter, params: {count: 2}}\n"
                   "settings: {threads: 100000}\n");
  auto r = test::run_cli({"validate", tmp / "q.yaml", "--plugin-path", test::test_plugin_dir()});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("settings.threads must be an int from 1 to 256") != std::string::npos);
}

TEST_CASE("--progress log prints whole lines naming the phase, the count and an ETA") {
  test::TempDir tmp("homesight-cli-progress");
  test::write_file(tmp / "p.yaml",
                   "pipeline: p\nsources:\n  test: {type: test.counter, params: {count: 6}}\n"
                   "nodes:\n  wait: {type: test.slow, params: {ms: 40}, inputs: {x: source.value}}\n");
  auto r = test::run_cli({"run", tmp / "p.yaml", "--out", tmp / "run", "--no-cache", "--progress", "log:0.05",
                          "--plugin-path", test::test_plugin_dir()});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("homesight: run: ") != std::string::npos);
  CHECK(r.err.find("/6 samples (") != std::string::npos);
  CHECK(r.err.find("ETA ") != std::string::npos);
  CHECK(r.err.find("homesight: run: 6/6 samples in ") != std::string::npos);
  CHECK(r.err.find('\r') == std::string::npos);  // no bar: a log keeps every line
  for (const char* bad : {"loud", "log:", "log:-1", "log:2x"}) {
    auto b = test::run_cli(
        {"run", tmp / "p.yaml", "--out", tmp / "bad", "--progress", bad, "--plugin-path", test::test_plugin_dir()});
    INFO(bad);
    CHECK(b.exit_code == 2);
    CHECK(b.err.find("--progress must be") != std::string::npos);
  }
}

TEST_CASE("--out refuses the run directory of another pipeline or configuration without --force") {
  test::TempDir tmp("homesight-cli-out");
  const std::string pipe =
      "pipeline: p\nsources:\n  test: {type: test.counter, params: {count: 3}}\n"
      "nodes:\n  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}\n";
  test::write_file(tmp / "p.yaml", pipe);
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"run",           tmp / "p.yaml",         "--out", tmp / "run", "--no-cache",
                                  "--plugin-path", test::test_plugin_dir()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_cli(args);
  };
  REQUIRE(run({}).exit_code == 0);
  test::write_file(tmp / "run/state/old.bin", "a state of the first run");
  CHECK(run({}).exit_code == 0);  // the same configuration again: fine
  const auto other = run({"--set", "scaled.factor=3"});
  INFO(other.err);
  CHECK(other.exit_code == 2);
  CHECK(other.err.find("holds a run of a different pipeline or configuration") != std::string::npos);
  CHECK(other.err.find("--force") != std::string::npos);
  CHECK(test::read_file(tmp / "run/config.resolved.yaml").find("factor: 2") != std::string::npos);  // untouched
  const auto forced = run({"--set", "scaled.factor=3", "--force"});
  INFO(forced.err);
  CHECK(forced.exit_code == 0);
  CHECK(test::read_file(tmp / "run/config.resolved.yaml").find("factor: 3") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(tmp / "run/state/old.bin"));  // the old run's state went with it
  CHECK(run({"--resume", "--force"}).exit_code == 2);
}
