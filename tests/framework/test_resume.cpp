// Nothing lost (docs/reliability.md): a run or sweep killed with SIGKILL at any point and re-run with
// --resume ends with exactly the results of a run that was never interrupted. The kill points
// are drawn from a seeded generator, so a failure replays.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <string>
#include <thread>

#include "executor_helpers.h"
#include "homesight/json.h"

extern char** environ;

using namespace homesight;

namespace {

// Starts the CLI in the background (output to `log`); returns its pid.
pid_t spawn_cli(const std::vector<std::string>& args, const std::string& log) {
  const std::string cli = test::binary_dir() + "/bin/homesight";
  std::vector<std::string> all{cli};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, cli.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  REQUIRE(rc == 0);
  return pid;
}

// Kills `pid` with SIGKILL after `ms` (or reaps it if it finished first); true when it was killed.
bool kill_after(pid_t pid, int ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}

// What must not depend on interruptions: results.json without its wall-clock timing, the errors,
// the taps. (The model's report also counts its fit_start() / fit_finish() calls in this
// process, which are none when its state came from the cache; what the fit saw must agree.)
std::string outcome(const std::string& run_dir) {
  Json results = test::read_json(run_dir + "/results.json");
  results.erase("timing");
  for (const char* calls : {"starts", "finishes", "whole_fits"}) results["nodes"]["model"].erase(calls);
  return results.dump(1) + "\n" + test::read_json(run_dir + "/errors.json").dump(1) + "\n" +
         test::read_file(run_dir + "/taps/slow.y.jsonl");
}

// Trained on one source, run on another, with a failing sample and an ordered (running) node;
// test.slow (cacheable) makes each sample take a while so kills land part-way.
const char* kPipeline = R"(
pipeline: resumable
settings: {fit_source: train, run_source: test}
sources:
  train: {type: test.counter, params: {count: 12}}
  test: {type: test.counter, params: {count: 24}}
nodes:
  slow: {type: test.slow, inputs: {x: source.value}, params: {ms: 15}}
  model: {type: test.streaming_mean, inputs: {x: slow.y}}
  fail: {type: test.fail_on, inputs: {x: model.y}, params: {sample: s0007}}
  running: {type: test.running_sum, inputs: {x: fail.y}}
  sums: {type: test.collect, inputs: {x: running.y}}
  collect: {type: test.collect, inputs: {x: fail.y}}
)";

}  // namespace

TEST_CASE("a run killed (SIGKILL) at random points and resumed has the results of an uninterrupted run") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", kPipeline);
  const std::vector<std::string> common{"run", tmp / "p.yaml", "--threads", "2", "--tap", "slow.y"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = common;
    a.insert(a.end(), extra.begin(), extra.end());
    return test::with_test_plugins(a);
  };
  const auto reference = test::run_cli(with({"--out", tmp / "reference", "--no-cache"}));
  REQUIRE_MESSAGE(reference.exit_code == 3, reference.err);  // s0007 fails
  const std::string expected = outcome(tmp / "reference");

  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> delay_ms(0, 700);
  int killed = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const std::string dir = tmp / ("trial" + std::to_string(trial)), run = dir + "/run", cache = dir + "/cache";
    // Killed once or twice in a row, each time part-way; then resumed to the end.
    const int kills = 1 + trial % 2;
    test::write_file(dir + "/.made", "");
    for (int k = 0; k < kills; ++k) {
      const std::vector<std::string> extra = k == 0
                                                 ? std::vector<std::string>{"--out", run, "--cache", cache}
                                                 : std::vector<std::string>{"--out", run, "--cache", cache, "--resume"};
      const int ms = delay_ms(rng);
      CAPTURE(trial);
      CAPTURE(ms);
      killed += kill_after(spawn_cli(with(extra), dir + "/log" + std::to_string(k)), ms);
    }
    const auto resumed = test::run_cli(with({"--out", run, "--cache", cache, "--resume"}));
    INFO("trial ", trial, ": ", resumed.err);
    CHECK(resumed.exit_code == 3);
    CHECK(outcome(run) == expected);
  }
  CHECK(killed >= 4);  // the draws kill most runs part-way (the rest finished first)
}

TEST_CASE("--resume: a finished run has nothing to do; another pipeline's directory is refused") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", kPipeline);
  const auto first = test::run_cli(test::with_test_plugins(
      {"run", tmp / "p.yaml", "--out", tmp / "run", "--cache", tmp / "cache", "--set", "slow.ms=0"}));
  REQUIRE(first.exit_code == 3);
  const std::string before = test::read_file(tmp / "run/results.json");
  const auto again = test::run_cli(test::with_test_plugins(
      {"run", tmp / "p.yaml", "--out", tmp / "run", "--cache", tmp / "cache", "--set", "slow.ms=0", "--resume"}));
  CHECK(again.exit_code == 3);  // that run's samples still failed
  CHECK(again.err.find("finished before (1 failed samples); nothing to resume") != std::string::npos);
  CHECK(test::read_file(tmp / "run/results.json") == before);

  const auto other = test::run_cli(test::with_test_plugins(
      {"run", tmp / "p.yaml", "--out", tmp / "run", "--cache", tmp / "cache", "--set", "slow.ms=1", "--resume"}));
  CHECK(other.exit_code == 2);
  CHECK(other.err.find("holds a run of a different pipeline") != std::string::npos);
  const auto uncached =
      test::run_cli(test::with_test_plugins({"run", tmp / "p.yaml", "--out", tmp / "run", "--no-cache", "--resume"}));
  CHECK(uncached.exit_code == 2);
  CHECK(uncached.err.find("--resume needs the cache") != std::string::npos);
}

TEST_CASE("a sweep killed (SIGKILL) part-way and resumed has the table of an uninterrupted sweep") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", kPipeline);
  auto sweep = [&](const std::string& out, const std::string& cache) {
    return test::with_test_plugins({"sweep", tmp / "p.yaml", "--grid", "fail.sample=s0001,s0002,s0003", "--measure",
                                    "collect.sum", "--measure", "sums.count", "--out", out, "--cache", cache});
  };
  const auto reference = test::run_cli(sweep(tmp / "reference", tmp / "reference-cache"));
  REQUIRE_MESSAGE(reference.exit_code == 3, reference.err);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> delay_ms(100, 1500);
  for (int trial = 0; trial < 2; ++trial) {
    const std::string dir = tmp / ("trial" + std::to_string(trial));
    test::write_file(dir + "/.made", "");
    kill_after(spawn_cli(sweep(dir + "/S", dir + "/cache"), dir + ".log"), delay_ms(rng));
    auto args = sweep(dir + "/S", dir + "/cache");
    args.push_back("--resume");
    const auto resumed = test::run_cli(args);
    INFO(resumed.err);
    CHECK(resumed.exit_code == 3);
    CHECK(test::read_file(dir + "/S/table.csv") == test::read_file(tmp / "reference/table.csv"));
  }
}
