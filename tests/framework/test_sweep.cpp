// Sweep expansion (homesight/runtime/sweep.h): value splitting, point order, zip, shards,
// validation of every point with errors at the --grid option, and the table.
#include <set>

#include "homesight/runtime/sweep.h"
#include "test_support.h"

using namespace homesight;

namespace {

const char* kPipeline = R"(pipeline: sw
sources:
  test: {type: test.counter, params: {count: 3}}
nodes:
  feat: {type: test.scale, inputs: {x: source.value}}
  met: {type: test.metric_user, inputs: {x: feat.y}}
  out: {type: test.collect, inputs: {x: met.y}}
)";

std::vector<std::string> messages(const ConfigErrors& e) {
  std::vector<std::string> out;
  for (const auto& d : e.diagnostics()) out.push_back(d.str());
  return out;
}

}  // namespace

TEST_CASE("values split at top-level commas only") {
  CHECK(split_sweep_values("1,2,3") == std::vector<std::string>{"1", "2", "3"});
  CHECK(split_sweep_values("[1,2], {a: 1, b: 2} ,'x,y',\"p,q\"") ==
        std::vector<std::string>{"[1,2]", "{a: 1, b: 2}", "'x,y'", "\"p,q\""});
  CHECK(split_sweep_values("squared_chord") == std::vector<std::string>{"squared_chord"});
  CHECK(split_sweep_values("").empty());
  CHECK(split_sweep_values("a,,b") == std::vector<std::string>{"a", "", "b"});
}

TEST_CASE("grid points: every combination, first axis slowest; zip axes advance together, innermost") {
  const SweepSpec spec = parse_sweep({"a.x=1,2", "b.y=p,q,r"}, {"c.z=10,20", "d.w=u,v"});
  const auto points = expand_sweep(spec);
  REQUIRE(points.size() == 2 * 3 * 2);
  CHECK(spec.targets() == std::vector<std::string>{"a.x", "b.y", "c.z", "d.w"});
  CHECK(points[0].sets() == std::vector<std::string>{"a.x=1", "b.y=p", "c.z=10", "d.w=u"});
  CHECK(points[1].sets() == std::vector<std::string>{"a.x=1", "b.y=p", "c.z=20", "d.w=v"});
  CHECK(points[2].sets() == std::vector<std::string>{"a.x=1", "b.y=q", "c.z=10", "d.w=u"});
  CHECK(points[11].sets() == std::vector<std::string>{"a.x=2", "b.y=r", "c.z=20", "d.w=v"});
  std::set<std::string> ids;
  for (std::size_t k = 0; k < points.size(); ++k) {
    CHECK(points[k].index == k);
    ids.insert(points[k].id);
  }
  CHECK(ids.size() == points.size());
  CHECK(points[3].id.rfind("p0003-", 0) == 0);
  // The id depends only on the point's values: the same sweep gives the same ids.
  CHECK(expand_sweep(parse_sweep({"a.x=1,2", "b.y=p,q,r"}, {"c.z=10,20", "d.w=u,v"}))[5].id == points[5].id);
  CHECK(points[0].params_json() == Json{{"a.x", 1}, {"b.y", "p"}, {"c.z", 10}, {"d.w", "u"}});
  // No axes: one point with no assignments (a plain run).
  const auto one = expand_sweep(parse_sweep({}, {}));
  REQUIRE(one.size() == 1);
  CHECK(one[0].assignments.empty());
}

TEST_CASE("malformed axes are errors at the option") {
  try {
    parse_sweep({"a.x=1,2", "ax=1", "a.x=3", "b.y=", "c.z=1,,2"}, {"d.w=1,2", "e.v=1"});
    FAIL("expected ConfigErrors");
  } catch (const ConfigErrors& e) {
    const auto m = messages(e);
    REQUIRE(m.size() == 5);
    CHECK(m[0] == "--grid ax=1: error: expected --grid NODE.PARAM=VALUE,VALUE,... (NODE is a node or a source)");
    CHECK(m[1] == "--grid a.x=3: error: 'a.x' is swept twice (also by --grid a.x=1,2)");
    CHECK(m[2] == "--grid b.y=: error: 'b.y' has no values to sweep");
    CHECK(m[3] == "--grid c.z=1,,2: error: 'c.z' has an empty value (two commas in a row?)");
    CHECK(m[4] ==
          "--zip e.v=1: error: zipped axes advance together and need the same number of values: 'e.v' has 1, "
          "'d.w' has 2");
  }
}

TEST_CASE("shards are contiguous, disjoint, cover every point and differ in size by at most one") {
  for (std::size_t n : {0u, 1u, 5u, 12u, 13u}) {
    for (std::size_t count : {1u, 2u, 3u, 4u, 7u}) {
      std::vector<std::size_t> all;
      std::size_t smallest = n + 1, largest = 0;
      for (std::size_t s = 0; s < count; ++s) {
        const auto part = shard_points(n, s, count);
        for (std::size_t i = 1; i < part.size(); ++i) CHECK(part[i] == part[i - 1] + 1);
        all.insert(all.end(), part.begin(), part.end());
        smallest = std::min(smallest, part.size());
        largest = std::max(largest, part.size());
      }
      REQUIRE(all.size() == n);
      for (std::size_t k = 0; k < n; ++k) CHECK(all[k] == k);
      CHECK(largest - smallest <= 1);
    }
  }
  CHECK(shard_points(10, 1, 3) == std::vector<std::size_t>{3, 4, 5});
  std::size_t i = 9, n = 9;
  parse_shard("2/5", i, n);
  CHECK(i == 2);
  CHECK(n == 5);
  CHECK_THROWS_WITH(parse_shard("5/5", i, n), "--shard 5/5: I counts from 0 and must be below N (5), got 5");
  CHECK_THROWS_WITH(parse_shard("1/0", i, n), "--shard 1/0: N must be at least 1");
  CHECK_THROWS_WITH(parse_shard("a/3", i, n), "--shard expects I/N (shard I of N, 0 <= I < N), got 'a/3'");
  CHECK_THROWS_WITH(parse_shard("3", i, n), "--shard expects I/N (shard I of N, 0 <= I < N), got '3'");
}

TEST_CASE("every point is validated; errors name the node and parameter at the --grid option, once") {
  test::TempDir dir("homesight-sweep");
  const std::string path = dir / "p.yaml";
  test::write_file(path, kPipeline);
  Registry& reg = test::test_registry();
  {
    const SweepSpec spec = parse_sweep({"met.metric=absolute,squared", "feat.factor=1,2.5"}, {});
    const auto graphs = load_sweep_graphs(path, reg, {}, spec, expand_sweep(spec));
    REQUIRE(graphs.size() == 4);
    CHECK(graphs[1].find_node("feat")->params["factor"] == 2.5);
    CHECK(graphs[2].find_node("met")->params["metric"] == "squared");
    CHECK(graphs[2].find_node("feat")->params["factor"] == 1.0);
  }
  const SweepSpec bad = parse_sweep(
      {"met.metrc=absolute", "feat.factor=1,abc,2000", "nope.x=1", "met.metric=absolute,squard"}, {"test.count=3,-1"});
  try {
    load_sweep_graphs(path, reg, {}, bad, expand_sweep(bad));
    FAIL("expected ConfigErrors");
  } catch (const ConfigErrors& e) {
    const auto m = messages(e);
    const std::vector<std::string> expected{
        "--grid met.metrc=absolute: error: node 'met' (test.metric_user) has no parameter 'metrc' (did you mean "
        "'metric'?)",
        "--grid nope.x=1: error: no node or source named 'nope'",
        "--grid feat.factor=1,abc,2000: error: parameter 'factor' of test.scale expects float, got string \"abc\"",
        "--grid feat.factor=1,abc,2000: error: parameter 'factor' of test.scale must be in [-1000, 1000], got 2000",
        "--grid met.metric=absolute,squard: error: parameter 'metric' of test.metric_user: no test_metric component "
        "named \"squard\" (did you mean 'squared'?); registered: absolute, squared",
        "--zip test.count=3,-1: error: parameter 'count' of test.counter must be >= 0, got -1"};
    for (const auto& x : expected) {
      INFO(x);
      CHECK(std::count(m.begin(), m.end(), x) == 1);
    }
    CHECK(m.size() == expected.size());
  }
}

TEST_CASE("the table: a row per point, parameters, status, then the numbers at depth 1 and 2") {
  const SweepSpec spec = parse_sweep({"a.x=1,2"}, {});
  const auto points = expand_sweep(spec);
  std::vector<Json> results{Json{{"samples", 4},
                                 {"failed", 0},
                                 {"nodes",
                                  {{"rec",
                                    {{"recall", 0.5},
                                     {"micro", {{"precision", 0.25}}},
                                     {"per_object", {{"cup", {{"recall", 1.0}}}}},
                                     {"pr_curve", Json::array({1, 2})},
                                     {"name", "x"}}}}}},
                            Json{{"samples", 4},
                                 {"failed", 1},
                                 {"nodes", {{"rec", {{"recall", 0.75}, {"ok", true}, {"undefined", nullptr}}}}}}};
  const SweepTable t = sweep_table(spec, points, results, {"ok", "failed_samples"});
  CHECK(t.columns == std::vector<std::string>{"point", "a.x", "status", "samples", "failed", "rec.recall",
                                              "rec.micro.precision", "rec.ok", "rec.undefined"});
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0] == std::vector<std::string>{"0", "1", "ok", "4", "0", "0.5", "0.25", "", ""});
  CHECK(t.rows[1] == std::vector<std::string>{"1", "2", "failed_samples", "4", "1", "0.75", "", "true", ""});
  CHECK(table_csv(t) ==
        "point,a.x,status,samples,failed,rec.recall,rec.micro.precision,rec.ok,rec.undefined\n0,1,ok,4,0,0.5,0.25,,\n"
        "1,2,failed_samples,4,1,0.75,,true,\n");
  CHECK(table_markdown(t) ==
        "| point | a.x | status | samples | failed | rec.recall | rec.micro.precision | rec.ok | rec.undefined |\n"
        "|---|---|---|---|---|---|---|---|---|\n"
        "| 0 | 1 | ok | 4 | 0 | 0.5 | 0.25 |  |  |\n"
        "| 1 | 2 | failed_samples | 4 | 1 | 0.75 |  | true |  |\n");
  // --measure picks columns, also deeper ones.
  const SweepTable m = sweep_table(spec, points, results, {"ok", "ok"}, {"rec.per_object.cup.recall", "rec.recall"});
  CHECK(m.columns == std::vector<std::string>{"point", "a.x", "status", "rec.per_object.cup.recall", "rec.recall"});
  CHECK(m.rows[0][3] == "1.0");
  CHECK(m.rows[1][3] == "");
  // A bare node name: all of that node's default measures.
  const SweepTable n = sweep_table(spec, points, results, {"ok", "ok"}, {"rec", "samples"});
  CHECK(n.columns == std::vector<std::string>{"point", "a.x", "status", "rec.recall", "rec.micro.precision", "rec.ok",
                                              "rec.undefined", "samples"});
}

TEST_CASE("timings are not table columns unless asked for: the table must not depend on the run") {
  const SweepSpec spec = parse_sweep({"a.x=1"}, {});
  const std::vector<Json> results{Json{{"samples", 1},
                                       {"failed", 0},
                                       {"nodes",
                                        {{"knn",
                                          {{"selection_ms", 7.5},
                                           {"models", 10},
                                           {"ms_per_frame", {{"mean", 3.0}}},
                                           {"seconds", 2.0},
                                           {"run", {{"fit_ms", 1.0}, {"queries", 4}}}}}}}}};
  const SweepTable t = sweep_table(spec, expand_sweep(spec), results, {"ok"});
  CHECK(t.columns ==
        std::vector<std::string>{"point", "a.x", "status", "samples", "failed", "knn.models", "knn.run.queries"});
  const SweepTable m = sweep_table(spec, expand_sweep(spec), results, {"ok"}, {"knn.selection_ms"});
  CHECK(m.rows[0].back() == "7.5");
}

TEST_CASE("an axis of several parameters joined by '+' sets each of them to each value") {
  const SweepSpec spec = parse_sweep({"feat.factor+feat.mode=2,3", "met.metric=absolute,squared"}, {});
  const auto points = expand_sweep(spec);
  REQUIRE(points.size() == 2 * 2);  // one axis, not a product of its parameters
  CHECK(spec.targets() == std::vector<std::string>{"feat.factor+feat.mode", "met.metric"});
  CHECK(split_targets("a.x+b.y") == std::vector<std::string>{"a.x", "b.y"});
  CHECK(points[2].sets() == std::vector<std::string>{"feat.factor=3", "feat.mode=3", "met.metric=absolute"});
  CHECK(points[2].params_json() == Json{{"feat.factor+feat.mode", 3}, {"met.metric", "absolute"}});

  auto error_of = [](std::vector<std::string> grid) {
    try {
      parse_sweep(grid, {});
    } catch (const ConfigErrors& e) {
      return messages(e);
    }
    return std::vector<std::string>{};
  };
  CHECK(error_of({"a.x+=1"}).size() == 1);
  CHECK(error_of({"a.x+b=1"}).size() == 1);
  const auto twice = error_of({"a.x+b.y=1", "b.y=2"});
  REQUIRE(twice.size() == 1);
  CHECK(twice[0] == "--grid b.y=2: error: 'b.y' is swept twice (also by --grid a.x+b.y=1)");
}

TEST_CASE("a joined axis is validated per parameter and its errors point at the option") {
  test::TempDir dir("homesight-sweep");
  const std::string path = dir / "p.yaml";
  test::write_file(path, kPipeline);
  Registry& reg = test::test_registry();
  const SweepSpec spec = parse_sweep({"feat.factor+test.count=2,3"}, {});
  const auto graphs = load_sweep_graphs(path, reg, {}, spec, expand_sweep(spec));
  REQUIRE(graphs.size() == 2);
  CHECK(graphs[1].find_node("feat")->params["factor"] == 3.0);
  CHECK(graphs[1].find_source("test")->params["count"] == 3);
  const SweepSpec bad = parse_sweep({"feat.factor+feat.mode=2"}, {});
  try {
    load_sweep_graphs(path, reg, {}, bad, expand_sweep(bad));
    FAIL("expected ConfigErrors");
  } catch (const ConfigErrors& e) {
    const auto m = messages(e);
    REQUIRE(m.size() == 1);
    CHECK(m[0].rfind("--grid feat.factor+feat.mode=2: error: parameter 'mode' of test.scale must be one of", 0) == 0);
  }
}
