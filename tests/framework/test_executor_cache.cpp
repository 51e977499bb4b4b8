// Node outputs are cached by node, parameters, upstream and sample identity: an unchanged re-run
// calls nothing cached, a changed parameter re-runs that node and what is downstream of it, and
// a damaged cache file is only a miss.
#include <filesystem>
#include <fstream>

#include "executor_helpers.h"

using namespace homesight;
using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

const char* kPipeline = R"(
pipeline: cached
sources:
  test: {type: test.counter, params: {count: 20}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  added: {type: test.add, inputs: {a: scaled.y}, params: {offset: 1}}
  collect: {type: test.collect, inputs: {x: added.sum}}
)";

struct Run {
  std::string dir;
  RunSummary summary;
  long long calls(const std::string& node) const { return test::calls(dir, node); }
  long long hits(const std::string& node) const { return test::cache_hits(dir, node); }
};

Run run_once(const TempDir& tmp, const std::string& name, const LoadOptions& load = {}, bool use_cache = true,
             int threads = 1) {
  Run r;
  r.dir = tmp / name;
  RunOptions o = quiet_options(r.dir, tmp / "cache", threads);
  o.use_cache = use_cache;
  r.summary = run(pipeline(kPipeline, load), test_registry(), o);
  return r;
}

double collected_sum(const Run& r) { return r.summary.results["nodes"]["collect"]["sum"].get<double>(); }

std::vector<fs::path> cache_files(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".bin") out.push_back(e.path());
  return out;
}

}  // namespace

TEST_CASE("a second run of an unchanged pipeline calls no cached node") {
  TempDir tmp("homesight-exec-cache");
  const Run first = run_once(tmp, "first");
  CHECK(first.calls("test") == 20);
  CHECK(first.calls("scaled") == 20);
  CHECK(first.calls("added") == 20);
  CHECK(first.hits("added") == 0);
  // 2 * sum(0..19) + 20 * 1
  CHECK(collected_sum(first) == doctest::Approx(400.0));
  CHECK(cache_files(tmp / "cache").size() == 40);

  const Run second = run_once(tmp, "second");
  CHECK(second.calls("added") == 0);
  CHECK(second.hits("added") == 20);
  // `added` answers from the cache, so neither its upstream nor the source is even asked.
  CHECK(second.calls("scaled") == 0);
  CHECK(second.hits("scaled") == 0);
  CHECK(second.calls("test") == 0);
  CHECK(second.calls("collect") == 20);  // not cacheable: runs every time
  CHECK(collected_sum(second) == doctest::Approx(400.0));

  // Threads do not change what is cached or found.
  const Run third = run_once(tmp, "third", {}, true, 2);
  CHECK(third.hits("added") == 20);
  CHECK(third.calls("added") == 0);
  CHECK(collected_sum(third) == doctest::Approx(400.0));
}

TEST_CASE("changing one parameter re-runs only that node and what is downstream of it") {
  TempDir tmp("homesight-exec-cache-param");
  run_once(tmp, "first");

  LoadOptions offset;
  offset.sets = {"added.offset=5"};
  const Run changed_added = run_once(tmp, "added", offset);
  CHECK(changed_added.calls("added") == 20);
  CHECK(changed_added.calls("scaled") == 0);
  CHECK(changed_added.hits("scaled") == 20);
  CHECK(collected_sum(changed_added) == doctest::Approx(380.0 + 100.0));

  LoadOptions factor;
  factor.sets = {"scaled.factor=3"};
  const Run changed_scaled = run_once(tmp, "scaled", factor);
  CHECK(changed_scaled.calls("scaled") == 20);
  CHECK(changed_scaled.calls("added") == 20);
  CHECK(collected_sum(changed_scaled) == doctest::Approx(570.0 + 20.0));

  // The source's parameters are part of every key (they may change what a sample holds).
  LoadOptions count;
  count.sets = {"test.count=25"};
  const Run more = run_once(tmp, "more", count);
  CHECK(more.calls("added") == 25);
  CHECK(more.hits("added") == 0);
  CHECK(more.calls("scaled") == 25);

  // The original pipeline is still entirely cached.
  const Run again = run_once(tmp, "again");
  CHECK(again.calls("added") == 0);
  CHECK(again.calls("scaled") == 0);
}

TEST_CASE("use_cache=false and cache: false disable the cache") {
  TempDir tmp("homesight-exec-cache-off");
  run_once(tmp, "first");
  const Run off = run_once(tmp, "off", {}, false);
  CHECK(off.calls("added") == 20);
  CHECK(off.calls("scaled") == 20);
  CHECK(off.hits("added") == 0);

  const std::string no_cache_node = R"(
pipeline: cache0
sources:
  test: {type: test.counter, params: {count: 20}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}, cache: false}
  collect: {type: test.collect, inputs: {x: scaled.y}}
)";
  for (const char* name : {"c1", "c2"}) {
    RunOptions o = quiet_options(tmp / name, tmp / "cache");
    run(pipeline(no_cache_node), test_registry(), o);
    CHECK(calls(tmp / name, "scaled") == 20);
  }
}

TEST_CASE("cache: true caches a node whose contract does not ask for it") {
  TempDir tmp("homesight-exec-cache-on");
  const std::string yaml = R"(
pipeline: cache1
sources:
  test: {type: test.counter, params: {count: 8}}
nodes:
  same: {type: test.noop, inputs: {x: source.value}, cache: true}
  collect: {type: test.collect, inputs: {x: same.y}}
)";
  for (const char* name : {"n1", "n2"}) {
    RunOptions o = quiet_options(tmp / name, tmp / "cache");
    RunSummary s = run(pipeline(yaml), test_registry(), o);
    CHECK(s.results["nodes"]["collect"]["sum"].get<double>() == doctest::Approx(28.0));
  }
  CHECK(calls(tmp / "n1", "same") == 8);
  CHECK(calls(tmp / "n2", "same") == 0);
  CHECK(cache_hits(tmp / "n2", "same") == 8);
}

TEST_CASE("nodes downstream of an ordered node are not cached") {
  TempDir tmp("homesight-exec-cache-ordered");
  const std::string yaml = R"(
pipeline: ordered
sources:
  test: {type: test.counter, params: {count: 10}}
nodes:
  running: {type: test.running_sum, inputs: {x: source.value}}
  scaled: {type: test.scale, inputs: {x: running.y}, params: {factor: 2}}
  collect: {type: test.collect, inputs: {x: scaled.y}}
)";
  for (const char* name : {"r1", "r2"}) {
    RunOptions o = quiet_options(tmp / name, tmp / "cache");
    RunSummary s = run(pipeline(yaml), test_registry(), o);
    CHECK(calls(tmp / name, "scaled") == 10);
    CHECK(calls(tmp / name, "running") == 10);
    CHECK(s.results["nodes"]["collect"]["sum"].get<double>() == doctest::Approx(2.0 * 165.0));
  }
}

TEST_CASE("a corrupt or mismatched cache file is a miss, and is overwritten") {
  TempDir tmp("homesight-exec-cache-corrupt");
  run_once(tmp, "first");
  auto files = cache_files(tmp / "cache");
  REQUIRE(files.size() == 40);

  // Damage every file a different way: truncated, a flipped byte, garbage, empty.
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string bytes = read_file(files[i].string());
    switch (i % 4) {
      case 0:
        bytes.resize(bytes.size() / 2);
        break;
      case 1:
        bytes[bytes.size() / 2] ^= 0x5a;
        break;
      case 2:
        bytes = std::string(bytes.size(), '\x7f');
        break;
      default:
        bytes.clear();
        break;
    }
    std::ofstream(files[i], std::ios::binary | std::ios::trunc) << bytes;
  }
  const Run damaged = run_once(tmp, "damaged");
  CHECK(damaged.summary.failed == 0);
  CHECK(damaged.calls("added") == 20);
  CHECK(damaged.calls("scaled") == 20);
  CHECK(collected_sum(damaged) == doctest::Approx(400.0));

  // They were rewritten: the next run is served from the cache again.
  const Run repaired = run_once(tmp, "repaired");
  CHECK(repaired.calls("added") == 0);
  CHECK(repaired.hits("added") == 20);
  CHECK(collected_sum(repaired) == doctest::Approx(400.0));
}
