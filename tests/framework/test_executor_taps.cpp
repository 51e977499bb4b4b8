// Taps write every value a port produced, one JSON object per line, in sample order.
#include <filesystem>
#include <sstream>

#include "../fixtures/plugins/test_types.h"
#include "executor_helpers.h"
#include "homesight/runtime/plugin_loader.h"

using namespace homesight;
using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

struct Spread {
  std::vector<double> values;
};

}  // namespace

namespace homesight {
HOMESIGHT_TYPE_NAME(Spread, "TestSpread");
}

namespace {

// x → [x, x + 0.5], and an empty list on sample 3.
class SpreadNode : public Node {
 public:
  static void declare(Contract& c) {
    c.input<testing::Number>("x", "input");
    c.output<Spread>("items", "two items per sample");
  }
  void process(ProcessContext& ctx) override {
    const double x = ctx.in<testing::Number>("x").v;
    ctx.out("items", ctx.sample().index == 3 ? Spread{} : Spread{{x, x + 0.5}});
  }
};

std::vector<Json> lines_of(const std::string& path) {
  std::vector<Json> out;
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) out.push_back(Json::parse(line));
  return out;
}

const char* kPipeline = R"(
pipeline: taps
sources:
  test: {type: test.counter, params: {count: 6}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 3}}
  failer: {type: test.fail_on, inputs: {x: scaled.y}, params: {sample: s0002}}
  collect: {type: test.collect, inputs: {x: failer.y}}
)";

}  // namespace

TEST_CASE("a tap writes one line per sample with sample, item, type and value") {
  TempDir tmp("homesight-exec-taps");
  for (int threads : {1, 2}) {
    const std::string out = tmp / ("run" + std::to_string(threads));
    RunOptions o = quiet_options(out, tmp / "cache", threads);
    o.taps = {"scaled.y", "source.value", "failer.y"};
    run(pipeline(kPipeline), test_registry(), o);

    const auto scaled = lines_of(out + "/taps/scaled.y.jsonl");
    REQUIRE(scaled.size() == 6);
    for (int i = 0; i < 6; ++i) {
      CHECK(scaled[i]["sample"] == "s000" + std::to_string(i));
      CHECK(scaled[i]["item"] == 0);
      CHECK(scaled[i]["type"] == "Number");
      CHECK(scaled[i]["value"].get<double>() == doctest::Approx(3.0 * i));
    }
    const auto source = lines_of(out + "/taps/source.value.jsonl");
    REQUIRE(source.size() == 6);
    CHECK(source[5]["value"].get<double>() == doctest::Approx(5.0));
    // Sample 2 failed in `failer`: it produced nothing there.
    const auto failed = lines_of(out + "/taps/failer.y.jsonl");
    REQUIRE(failed.size() == 5);
    CHECK(failed[2]["sample"] == "s0003");
  }
  CHECK(read_file(tmp / "run1/taps/scaled.y.jsonl") == read_file(tmp / "run2/taps/scaled.y.jsonl"));
  CHECK(read_file(tmp / "run1/taps/failer.y.jsonl") == read_file(tmp / "run2/taps/failer.y.jsonl"));
}

TEST_CASE("a tapped node runs even when nothing downstream needs it, and cached values are tapped too") {
  TempDir tmp("homesight-exec-taps-cache");
  for (const char* name : {"first", "second"}) {
    const std::string out = tmp / name;
    RunOptions o = quiet_options(out, tmp / "cache");
    o.taps = {"scaled.y"};
    run(pipeline(R"(
pipeline: taps_cached
sources:
  test: {type: test.counter, params: {count: 4}}
nodes:
  scaled: {type: test.scale, inputs: {x: source.value}, params: {factor: 3}}
  added: {type: test.add, inputs: {a: scaled.y}}
  collect: {type: test.collect, inputs: {x: added.sum}}
)"),
        test_registry(), o);
    CHECK(lines_of(out + "/taps/scaled.y.jsonl").size() == 4);
  }
  CHECK(calls(tmp / "second", "scaled") == 0);
  CHECK(cache_hits(tmp / "second", "scaled") == 4);
  CHECK(read_file(tmp / "first/taps/scaled.y.jsonl") == read_file(tmp / "second/taps/scaled.y.jsonl"));
}

TEST_CASE("a list-valued port writes one line per element") {
  TempDir tmp("homesight-exec-taps-list");
  Registry registry;
  REQUIRE(load_plugin_file(registry, test_plugin("testnodes")).loaded);
  registry.type<Spread>(
      "test list", [](const Spread& s) { return Json(s.values); }, {}, {}, /*is_list=*/true);
  registry.node<SpreadNode>("local.spread");
  const Graph g = pipeline(R"(
pipeline: list
sources:
  test: {type: test.counter, params: {count: 5}}
nodes:
  spread: {type: local.spread, inputs: {x: source.value}}
)",
                           {}, &registry);
  RunOptions o = quiet_options(tmp / "run", tmp / "cache", 2);
  o.taps = {"spread.items"};
  run(g, registry, o);
  const auto lines = lines_of(tmp / "run/taps/spread.items.jsonl");
  REQUIRE(lines.size() == 8);  // 2 per sample, none for sample 3
  CHECK(lines[0]["sample"] == "s0000");
  CHECK(lines[1]["item"] == 1);
  CHECK(lines[1]["value"].get<double>() == doctest::Approx(0.5));
  CHECK(lines[1]["type"] == "TestSpread");
  CHECK(lines[6]["sample"] == "s0004");
  CHECK(lines[6]["item"] == 0);
  CHECK(lines[6]["value"].get<double>() == doctest::Approx(4.0));
}

TEST_CASE("an unknown tap is a config error naming it, before anything runs") {
  TempDir tmp("homesight-exec-taps-bad");
  auto attempt = [&](const std::string& tap) {
    RunOptions o = quiet_options(tmp / "run", tmp / "cache");
    o.taps = {tap};
    run(pipeline(kPipeline), test_registry(), o);
  };
  CHECK_THROWS_WITH_AS(attempt("scaledd.y"), doctest::Contains("tap 'scaledd.y'"), Error);
  CHECK_THROWS_WITH_AS(attempt("scaledd.y"), doctest::Contains("did you mean 'scaled'?"), Error);
  CHECK_THROWS_WITH_AS(attempt("scaled.z"), doctest::Contains("no output 'z'"), Error);
  CHECK_THROWS_WITH_AS(attempt("source.values"), doctest::Contains("did you mean 'value'?"), Error);
  CHECK_THROWS_WITH_AS(attempt("scaled"), doctest::Contains("NODE.PORT"), Error);
  try {
    attempt("scaled.z");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Config);
  }
  CHECK_FALSE(fs::exists(tmp / "run"));
}
