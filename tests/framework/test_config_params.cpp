// Parameters against their contracts: unknown names, types, ranges, choices, components,
// required parameters, defaults; through pipelines and through resolve_params directly.
#include "test_config_helpers.h"

using namespace homesight;
using homesight::test::config_errors;
using homesight::test::load_text;
using homesight::test::only_error;

namespace {

class NullNode : public Node {
 public:
  void process(ProcessContext&) override {}
};

// Contracts the test plugin does not have: a required parameter, a bool, a ranged list, a
// component kind nobody registers, and a node with no parameters at all.
const Registry& custom_registry() {
  static const Registry* registry = [] {
    auto* r = new Registry();
    Contract src;
    src.set_type("t.source");
    src.set_source();
    src.output("value", "Number", "a number");
    r->add_node(src, [] { return std::unique_ptr<Node>(new NullNode()); });
    Contract c;
    c.set_type("t.req");
    c.input("x", "Number", "input");
    c.param_required("path", ParamType::String, "a file to read");
    c.param_bool("flag", false, "a switch");
    c.param_list("sizes", Json::array({1, 2}), "sizes").range(0, 10);
    c.param_component("strategy", "nothing_kind", "x", "a component of a kind nobody registers");
    r->add_node(c, [] { return std::unique_ptr<Node>(new NullNode()); });
    Contract bare;
    bare.set_type("t.bare");
    bare.input("x", "Number", "input");
    r->add_node(bare, [] { return std::unique_ptr<Node>(new NullNode()); });
    return r;
  }();
  return *registry;
}

std::vector<std::string> custom_errors(const std::string& text) {
  try {
    load_graph_text(text, "pipe.yaml", custom_registry());
  } catch (const ConfigErrors& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.str());
    return out;
  }
  return {};
}

}  // namespace

TEST_CASE("every parameter error of a pipeline, reported together at the most specific place") {
  const std::string text =
      "sources:\n"                           // 1
      "  test:\n"                            // 2
      "    type: test.counter\n"             // 3
      "    params:\n"                        // 4
      "      count: -1\n"                    // 5
      "      sequence_length: 2.5\n"         // 6
      "nodes:\n"                             // 7
      "  scaled:\n"                          // 8
      "    type: test.scale\n"               // 9
      "    params:\n"                        // 10
      "      factr: 2\n"                     // 11
      "      mode: sqare\n"                  // 12
      "    inputs: {x: source.value}\n"      // 13
      "  big:\n"                             // 14
      "    type: test.scale\n"               // 15
      "    params: {factor: 2000}\n"         // 16
      "    inputs: {x: source.value}\n"      // 17
      "  typed:\n"                           // 18
      "    type: test.scale\n"               // 19
      "    params: {factor: abc}\n"          // 20
      "    inputs: {x: source.value}\n"      // 21
      "  metric:\n"                          // 22
      "    type: test.metric_user\n"         // 23
      "    params: {metric: absolut}\n"      // 24
      "    inputs: {x: big.y}\n"             // 25
      "  weird:\n"                           // 26
      "    type: test.scale\n"               // 27
      "    params: {zzz: 1, factor: [1]}\n"  // 28
      "    inputs: {x: source.value}\n";     // 29
  auto errors = config_errors(text);
  REQUIRE(errors.size() == 9);
  CHECK(errors[0] == "pipe.yaml:5:14: error: parameter 'count' of test.counter must be >= 0, got -1");
  CHECK(errors[1] == "pipe.yaml:6:24: error: parameter 'sequence_length' of test.counter expects int, got float 2.5");
  CHECK(errors[2] ==
        "pipe.yaml:11:7: error: node 'scaled' (test.scale) has no parameter 'factr' (did you mean 'factor'?)");
  CHECK(errors[3] ==
        "pipe.yaml:12:13: error: parameter 'mode' of test.scale must be one of linear, square; got \"sqare\" (did you "
        "mean 'square'?)");
  CHECK(errors[4] == "pipe.yaml:16:22: error: parameter 'factor' of test.scale must be in [-1000, 1000], got 2000");
  CHECK(errors[5] == "pipe.yaml:20:22: error: parameter 'factor' of test.scale expects float, got string \"abc\"");
  CHECK(errors[6] ==
        "pipe.yaml:24:22: error: parameter 'metric' of test.metric_user: no test_metric component named \"absolut\" "
        "(did you mean 'absolute'?); registered: absolute, squared");
  CHECK(errors[7] ==
        "pipe.yaml:28:14: error: node 'weird' (test.scale) has no parameter 'zzz'; its parameters are: factor, mode");
  CHECK(errors[8] == "pipe.yaml:28:30: error: parameter 'factor' of test.scale expects float, got a list");
}

TEST_CASE("a component name that is not close to any registered one lists what is registered") {
  auto e = only_error(std::string(test::kOneSource) +
                      "nodes: {m: {type: test.metric_user, params: {metric: cosine}, inputs: {x: source.value}}}\n");
  CHECK(e ==
        "pipe.yaml:3:54: error: parameter 'metric' of test.metric_user: no test_metric component named \"cosine\"; "
        "registered: absolute, squared");
}

TEST_CASE("strings take any scalar as written; null means the default; floats take ints") {
  Graph g = load_text(std::string(test::kOneSource) +
                      "nodes:\n"
                      "  a: {type: test.fail_on, params: {sample: 007}, inputs: {x: source.value}}\n"
                      "  b: {type: test.fail_on, params: {sample: 1.50}, inputs: {x: source.value}}\n"
                      "  c: {type: test.fail_on, params: {sample: ~}, inputs: {x: source.value}}\n"
                      "  d: {type: test.scale, params: {factor: 3, mode: ~}, inputs: {x: source.value}}\n"
                      "  e: {type: test.metric_user, params: {metric: squared}, inputs: {x: source.value}}\n");
  CHECK(g.find_node("a")->params["sample"] == "007");
  CHECK(g.find_node("b")->params["sample"] == "1.50");
  CHECK(g.find_node("c")->params["sample"] == "");
  CHECK(g.find_node("c")->explicit_params.empty());
  const Json& d = g.find_node("d")->params;
  CHECK(d["factor"].is_number_float());
  CHECK(d["factor"].get<double>() == 3.0);
  CHECK(d["mode"] == "linear");
  CHECK(g.find_node("d")->explicit_params == std::vector<std::string>{"factor"});
  CHECK(g.find_node("e")->params["metric"] == "squared");
}

TEST_CASE("params must be a map") {
  auto e = only_error(std::string(test::kOneSource) +
                      "nodes: {a: {type: test.scale, params: [1, 2], inputs: {x: source.value}}}\n");
  CHECK(e == "pipe.yaml:3:39: error: node 'a': 'params' is a map of name: value, not a list");
}

TEST_CASE("a required parameter left out (or null) is reported at the node; bools, lists, components checked") {
  auto errors = custom_errors(
      "sources: {test: {type: t.source}}\n"                            // 1
      "nodes:\n"                                                       // 2
      "  a:\n"                                                         // 3
      "    type: t.req\n"                                              // 4
      "    inputs: {x: source.value}\n"                                // 5
      "  b:\n"                                                         // 6
      "    type: t.req\n"                                              // 7
      "    params: {path: ~, flag: 1, sizes: [3, 11], strategy: y}\n"  // 8
      "    inputs: {x: source.value}\n"                                // 9
      "  c:\n"                                                         // 10
      "    type: t.bare\n"                                             // 11
      "    params: {anything: 1}\n"                                    // 12
      "    inputs: {x: source.value}\n");                              // 13
  REQUIRE(errors.size() == 6);
  CHECK(errors[0] == "pipe.yaml:3:3: error: node 'a' (t.req): missing required parameter 'path' (string)");
  CHECK(errors[1] == "pipe.yaml:6:3: error: node 'b' (t.req): missing required parameter 'path' (string)");
  CHECK(errors[2] == "pipe.yaml:8:29: error: parameter 'flag' of t.req expects bool, got int 1");
  CHECK(errors[3] == "pipe.yaml:8:39: error: parameter 'sizes' of t.req: item 2 must be in [0, 10], got 11");
  CHECK(
      errors[4] ==
      "pipe.yaml:8:58: error: parameter 'strategy' of t.req: no nothing_kind component named \"y\"; none of that kind "
      "is registered (is its plugin loaded?)");
  CHECK(errors[5] == "pipe.yaml:12:14: error: node 'c' (t.bare) has no parameter 'anything'; it takes no parameters");
}

TEST_CASE("resolve_params on its own (as NodeHarness uses it)") {
  const Contract& scale = test::test_registry().find_node("test.scale")->contract;
  std::vector<Diagnostic> diags;
  SUBCASE("defaults filled in, contract order") {
    Json out = resolve_params(scale, Json::parse(R"({"mode": "square"})"), test::test_registry(), "n", {}, {}, diags);
    CHECK(diags.empty());
    CHECK(out.dump() == R"({"factor":1.0,"mode":"square"})");
  }
  SUBCASE("located by the locations map, else by the block") {
    std::map<std::string, SourceLocation> where{{"factor", {"f.yaml", 7, 9}}};
    resolve_params(scale, Json::parse(R"({"factor": "x", "bogus": 1})"), test::test_registry(), "n", where,
                   SourceLocation{"f.yaml", 5, 3}, diags);
    REQUIRE(diags.size() == 2);
    CHECK(diags[0].str() ==
          "f.yaml:5:3: error: node 'n' (test.scale) has no parameter 'bogus'; its parameters are: factor, mode");
    CHECK(diags[1].str() == "f.yaml:7:9: error: parameter 'factor' of test.scale expects float, got string \"x\"");
  }
  SUBCASE("the harness passes the type as the name: messages then name only the type") {
    resolve_params(scale, Json::parse(R"({"factor": 1e9})"), test::test_registry(), "test.scale", {},
                   SourceLocation{"<harness test.scale>", 0, 0}, diags);
    REQUIRE(diags.size() == 1);
    CHECK(diags[0].str() ==
          "<harness test.scale>: error: parameter 'factor' of test.scale must be in [-1000, 1000], got 1000000000");
  }
  SUBCASE("a non-map is refused") {
    resolve_params(scale, Json::array({1}), test::test_registry(), "n", {}, SourceLocation{"f.yaml", 2, 1}, diags);
    REQUIRE(diags.size() == 1);
    CHECK(diags[0].str() ==
          "f.yaml:2:1: error: node 'n' (test.scale): parameters must be a map of name: value, got a list");
  }
}
