// Node reports are part of what is cached: the chapter 6 pipeline (pipelines/thesis/knn.yaml,
// shrunk) run cold, warm (everything from the cache), resumed after a SIGKILL, and over a cache
// that lost every other entry gives the same results.json, byte for byte once its `timing`
// section (the only wall-clock figures) is removed. Before, a warm run reported 0 frames for the
// normals and segmentation (their samples came from the cache), dropped the segmentation's
// warnings and 0 skipped training samples for each knn (its model came from the cache).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "homesight/json.h"
#include "test_support.h"

extern char** environ;

using namespace homesight;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> run_args(const std::string& out, const std::string& cache) {
  return {"run",       test::source_dir() + "/pipelines/thesis/knn.yaml",
          "--var",     "objects=3",
          "--var",     "per_angle=6",
          "--var",     "test_per_angle=2",
          "--threads", "2",
          "--out",     out,
          "--cache",   cache};
}

// results.json without `timing`; everything else in it must not depend on the cache.
std::string without_timing(const std::string& run_dir) {
  Json r = Json::parse(test::read_file(run_dir + "/results.json"));
  REQUIRE(r.contains("timing"));
  r.erase("timing");
  return r.dump(2);
}

std::size_t cache_entries(const std::string& cache) {
  std::size_t n = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(cache, ec), end; !ec && it != end; it.increment(ec))
    n += it->path().extension() == ".bin";
  return n;
}

// Starts the CLI and kills it (SIGKILL) once `cache` holds `entries` files; false when it
// finished first.
bool run_and_kill(const std::vector<std::string>& args, const std::string& cache, std::size_t entries,
                  const std::string& log) {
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
  REQUIRE(posix_spawn(&pid, cli.c_str(), &files, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&files);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) != pid) {
    if (cache_entries(cache) >= entries) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

}  // namespace

TEST_CASE("a warm, resumed or partly cached run reports exactly what a cold run reports") {
  test::TempDir tmp("homesight-cached-reports");
  const std::string cache = tmp / "cache";
  const auto cold = test::run_cli(run_args(tmp / "cold", cache));
  REQUIRE_MESSAGE(cold.exit_code == 0, cold.err);
  const std::string expected = without_timing(tmp / "cold");
  const Json nodes = Json::parse(test::read_file(tmp / "cold/results.json"))["nodes"];
  // What a cached run used to lose is there to lose: frames counted, warnings, skipped views.
  REQUIRE(nodes["normals"]["frames"].get<int>() > 0);
  REQUIRE(nodes["segment"]["frames"] == nodes["normals"]["frames"]);
  REQUIRE_FALSE(nodes["segment"]["warnings"].empty());
  REQUIRE(nodes["knn_sprh"]["skipped_training_samples"].get<int>() > 0);
  REQUIRE(nodes["knn_sprh"]["run"]["queries"].get<int>() > 0);

  // Warm: every cacheable output and every model from the cache.
  const auto warm = test::run_cli(run_args(tmp / "warm", cache));
  REQUIRE_MESSAGE(warm.exit_code == 0, warm.err);
  CHECK(without_timing(tmp / "warm") == expected);

  // Killed part-way (SIGKILL) into a fresh cache, then --resume.
  const std::string fresh = tmp / "fresh-cache";
  // A few dozen entries in (the fit, or early in the run). A machine fast enough to finish first
  // leaves --resume nothing to do, and the check still holds.
  if (!run_and_kill(run_args(tmp / "resumed", fresh), fresh, 40, tmp / "killed.log"))
    MESSAGE("the run finished before it could be killed");
  auto args = run_args(tmp / "resumed", fresh);
  args.push_back("--resume");
  const auto resumed = test::run_cli(args);
  REQUIRE_MESSAGE(resumed.exit_code == 0, resumed.err);
  CHECK(without_timing(tmp / "resumed") == expected);

  // Every other entry of the first cache lost: samples mix hits and misses, some models refit.
  std::vector<fs::path> entries;
  for (const auto& e : fs::recursive_directory_iterator(cache))
    if (e.path().extension() == ".bin") entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  REQUIRE(entries.size() > 20);
  for (std::size_t i = 0; i < entries.size(); i += 2) fs::remove(entries[i]);
  const auto mixed = test::run_cli(run_args(tmp / "mixed", cache));
  REQUIRE_MESSAGE(mixed.exit_code == 0, mixed.err);
  CHECK(without_timing(tmp / "mixed") == expected);
}
