// Resource bounds (docs/reliability.md): `--max-memory` turns an allocation past the limit into a failed
// sample with a clear error, and a pipeline of 10,000 nodes loads and runs well inside a 1 GB
// address space. (PCD files past the limit: tests/plugins/io/test_pcd_memory.cpp.) Sanitizer
// builds cannot limit their address space: their shadow memory is in it.
#include <string>

#include "executor_helpers.h"
#include "homesight/json.h"

using namespace homesight;

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
TEST_CASE("--max-memory: an allocation past the limit fails the sample that asked, with a clear error") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", R"(
pipeline: greedy
sources:
  test: {type: test.counter, params: {count: 4}}
nodes:
  greedy: {type: test.misbehave, inputs: {x: source.value}, params: {sample: s0001, what: allocate, megabytes: 8192}}
  collect: {type: test.collect, inputs: {x: greedy.y}}
)");
  const auto r =
      test::run_cli(test::with_test_plugins({"run", tmp / "p.yaml", "--out", tmp / "run", "--max-memory", "2G"}));
  CHECK_MESSAGE(r.exit_code == 3, r.err);
  const Json errors = test::read_json(tmp / "run/errors.json");
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]["sample"] == "s0001");
  CHECK(errors[0]["node"] == "greedy");
  CHECK(errors[0]["message"].get<std::string>().find("ran out of memory") != std::string::npos);
  CHECK(test::read_json(tmp / "run/results.json")["nodes"]["collect"]["values"] == Json::array({0.0, 2.0, 3.0}));
}

TEST_CASE("a 10,000-node pipeline validates and runs inside --max-memory 1G") {
  test::TempDir tmp;
  std::string yaml =
      "pipeline: long\nsettings: {fit_source: test}\nsources:\n  test: {type: test.counter, params: {count: "
      "3}}\nnodes:\n"
      "  n0: {type: test.noop, inputs: {x: source.value}}\n";
  for (int i = 1; i < 10000; ++i)
    yaml += "  n" + std::to_string(i) + ": {type: test.noop, inputs: {x: n" + std::to_string(i - 1) + ".y}}\n";
  yaml +=
      "  model: {type: test.mean_model, inputs: {x: n9999.y}}\n  collect: {type: test.collect, inputs: {x: model.y}}\n";
  test::write_file(tmp / "long.yaml", yaml);
  const auto r = test::run_cli(
      test::with_test_plugins({"run", tmp / "long.yaml", "--out", tmp / "run", "--no-cache", "--max-memory", "1G"}));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const Json results = test::read_json(tmp / "run/results.json");
  CHECK(results["samples"] == 3);
  CHECK(results["nodes"]["collect"]["values"] == Json::array({-1.0, 0.0, 1.0}));
}
#else
TEST_CASE("memory limits are not testable in a sanitizer build") { MESSAGE("skipped: sanitizer build"); }
#endif
