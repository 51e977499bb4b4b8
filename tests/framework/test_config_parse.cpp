// Parsing a pipeline: YAML syntax, scalar typing, top-level and stanza keys, node types,
// duplicate keys, the plan's order, and the resolved config reloading to the same graph.
#include <cmath>

#include "test_config_helpers.h"

using namespace homesight;
using homesight::test::config_errors;
using homesight::test::load_text;
using homesight::test::only_error;

TEST_CASE("yaml_to_json types scalars by the YAML 1.2 core schema") {
  Json j = yaml_to_json(
      "i: 42\nneg: -7\nhex: 0x1F\noct: 0o17\nf: 2.5\nexp: 1e3\ninf: .inf\nninf: -.Inf\nnan: .nan\n"
      "t: true\nF: False\nn: ~\nn2: null\nempty:\ns: hello\nq: \"42\"\nsq: 'true'\nyes: yes\n"
      "list: [1, a, 2.0]\nmap: {k: v}\nblock: |\n  text\n");
  CHECK(j["i"] == 42);
  CHECK(j["i"].is_number_integer());
  CHECK(j["neg"] == -7);
  CHECK(j["hex"] == 31);
  CHECK(j["oct"] == 15);
  CHECK(j["f"].is_number_float());
  CHECK(j["f"].get<double>() == 2.5);
  CHECK(j["exp"].is_number_float());
  CHECK(j["exp"].get<double>() == 1000.0);
  CHECK(std::isinf(j["inf"].get<double>()));
  CHECK(j["ninf"].get<double>() < 0);
  CHECK(std::isnan(j["nan"].get<double>()));
  CHECK(j["t"] == true);
  CHECK(j["F"] == false);
  CHECK(j["n"].is_null());
  CHECK(j["n2"].is_null());
  CHECK(j["empty"].is_null());
  CHECK(j["s"] == "hello");
  CHECK(j["q"] == "42");     // quoted: always a string
  CHECK(j["sq"] == "true");  // single-quoted too
  CHECK(j["yes"] == "yes");  // YAML 1.1 booleans are strings in 1.2
  CHECK(j["list"] == Json::parse(R"([1, "a", 2.0])"));
  CHECK(j["map"]["k"] == "v");
  CHECK(j["block"] == "text\n");
}

TEST_CASE("yaml_to_json reports syntax errors and duplicate keys with their location") {
  try {
    yaml_to_json("a: 1\nb: 2\n  c: 3\n", "snippet.yaml");
    FAIL("no error");
  } catch (const ConfigErrors& e) {
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].str() == "snippet.yaml:3:4: error: YAML syntax error: illegal map value");
  }
  try {
    yaml_to_json("a: 1\nb: 2\na: 3\n", "snippet.yaml");
    FAIL("no error");
  } catch (const ConfigErrors& e) {
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].str() == "snippet.yaml:3:1: error: duplicate key 'a' (first at snippet.yaml:1:1)");
  }
}

TEST_CASE("a YAML syntax error in a pipeline is reported at yaml-cpp's mark, 1-based") {
  // A key indented less than its siblings: yaml-cpp stops right there.
  CHECK(only_error("sources:\n  test: {type: test.counter}\nnodes:\n  a:\n    type: test.noop\n   inputs: {}\n") ==
        "pipe.yaml:6:4: error: YAML syntax error: end of map not found");
  // An unclosed flow map: yaml-cpp only notices where the text ends.
  CHECK(only_error("sources:\n  test: {type: test.counter}\nnodes:\n  a: {type: test.noop\n") ==
        "pipe.yaml:5:1: error: YAML syntax error: end of map flow not found");
  // An alias to an anchor that does not exist.
  CHECK(only_error("sources:\n  test: *nothing\n") ==
        "pipe.yaml:2:9: error: YAML syntax error: the referenced anchor is not defined");
}

TEST_CASE("unknown top-level key: did you mean, and the list of valid keys") {
  auto e = only_error(std::string(test::kOneSource) + "node:\n  a: {type: test.noop}\n");
  CHECK(e ==
        "pipe.yaml:3:1: error: unknown top-level key 'node' (did you mean 'nodes'?); valid keys: pipeline, doc, "
        "include, vars, sources, nodes, settings");
  auto far = only_error(std::string(test::kOneSource) + "zzzzzz: 1\n");
  CHECK(far ==
        "pipe.yaml:3:1: error: unknown top-level key 'zzzzzz'; valid keys: pipeline, doc, include, vars, sources, "
        "nodes, settings");
}

TEST_CASE("a pipeline file must be a map; an empty one has no sources") {
  auto e = only_error("- a\n- b\n");
  CHECK(e.rfind("pipe.yaml:1:1: error: a pipeline file is a map of top-level keys", 0) == 0);
  CHECK(only_error("# nothing here\n") ==
        "pipe.yaml:1:1: error: the pipeline has no sources: add a 'sources:' map, e.g. `sources: {test: {type: "
        "io.pcd}}`");
}

TEST_CASE("node stanza: unknown key, missing type, unknown type, source type used as a node") {
  const std::string text = std::string(test::kOneSource) +                        // lines 1-2
                           "nodes:\n"                                             // 3
                           "  a:\n"                                               // 4
                           "    type: test.noop\n"                                // 5
                           "    input: {x: source.value}\n"                       // 6
                           "  b:\n"                                               // 7
                           "    inputs: {x: source.value}\n"                      // 8
                           "  c: {type: test.scal, inputs: {x: source.value}}\n"  // 9
                           "  d: {type: test.counter}\n";                         // 10
  auto errors = config_errors(text);
  REQUIRE(errors.size() == 5);
  CHECK(errors[0] == "pipe.yaml:4:3: error: node 'a' (test.noop): required input 'x' (Number) is not connected");
  CHECK(errors[1] ==
        "pipe.yaml:6:5: error: node 'a': unknown key 'input' (did you mean 'inputs'?); valid keys: type, params, "
        "inputs, cache, fit_every, doc");
  CHECK(errors[2] == "pipe.yaml:7:3: error: node 'b' has no 'type'");
  CHECK(errors[3] == "pipe.yaml:9:13: error: node 'c': unknown node type 'test.scal' (did you mean 'test.scale'?)");
  CHECK(errors[4] ==
        "pipe.yaml:10:13: error: node 'd': 'test.counter' is a source type; declare it under 'sources:' and wire its "
        "outputs as source.<port>");
}

TEST_CASE("source stanza: unknown source type and a processing node used as a source") {
  auto errors = config_errors(
      "sources:\n"
      "  train: {type: test.countr}\n"              // 2
      "  test: {type: test.noop}\n"                 // 3
      "  val: {type: test.counter, parms: {}}\n");  // 4
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] ==
        "pipe.yaml:2:17: error: source 'train': unknown source type 'test.countr' (did you mean 'test.counter'?)");
  CHECK(errors[1] ==
        "pipe.yaml:3:16: error: source 'test': 'test.noop' is not a source type; declare it under 'nodes:'");
  CHECK(errors[2] ==
        "pipe.yaml:4:29: error: source 'val': unknown key 'parms' (did you mean 'params'?); valid keys: type, params, "
        "doc");
}

TEST_CASE("duplicate keys are found although yaml-cpp accepts them") {
  auto errors = config_errors(
      "sources:\n"
      "  test: {type: test.counter, params: {count: 3, count: 4}}\n"  // 2
      "nodes:\n"                                                      // 3
      "  a: {type: test.noop, inputs: {x: source.value}}\n"           // 4
      "  a: {type: test.noop, inputs: {x: source.value}}\n");         // 5
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "pipe.yaml:2:49: error: duplicate key 'count' (first at pipe.yaml:2:39)");
  CHECK(errors[1] == "pipe.yaml:5:3: error: duplicate node name 'a' (first defined at pipe.yaml:4:3)");
}

TEST_CASE("names: identifiers only, 'source' reserved, no node named like a source") {
  auto errors = config_errors(
      "sources:\n"
      "  test: {type: test.counter}\n"
      "nodes:\n"
      "  1st: {type: test.noop, inputs: {x: source.value}}\n"     // 4
      "  source: {type: test.noop, inputs: {x: source.value}}\n"  // 5
      "  test: {type: test.noop, inputs: {x: source.value}}\n");  // 6
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] ==
        "pipe.yaml:4:3: error: invalid node name '1st': names are letters, digits and '_', not starting with a digit");
  CHECK(errors[1] ==
        "pipe.yaml:5:3: error: 'source' is reserved (wiring reads the current source as source.<port>): give the node "
        "another name");
  CHECK(errors[2] == "pipe.yaml:6:3: error: node 'test' has the same name as the source defined at pipe.yaml:2:3");
}

TEST_CASE("a valid pipeline: names, defaults, settings, stable topological order") {
  Graph g = load_text(
      "pipeline: demo\n"
      "doc: a small demo\n"
      "sources:\n"
      "  train: {type: test.counter, params: {count: 5}}\n"
      "  test: {type: test.counter, params: {count: 10}}\n"
      "nodes:\n"
      "  total: {type: test.sum, inputs: {xs: [b.y, a.y]}}\n"
      "  b: {type: test.scale, params: {factor: 2}, inputs: {x: a.y}, cache: false}\n"
      "  a: {type: test.noop, inputs: {x: source.value}}\n"
      "  c: {type: test.noop, inputs: {x: source.value}}\n"
      "settings: {on_error: abort, threads: 3}\n",
      {}, "dir/x.yaml");
  CHECK(g.name == "demo");
  CHECK(g.doc == "a small demo");
  CHECK(g.file == "dir/x.yaml");
  REQUIRE(g.nodes.size() == 4);
  // Each step takes the first ready node in file order: a (total and b wait for it; a comes
  // before c), then b (now ready, before c), then total, then c.
  CHECK(g.nodes[0].name == "a");
  CHECK(g.nodes[1].name == "b");
  CHECK(g.nodes[2].name == "total");
  CHECK(g.nodes[3].name == "c");
  const NodeConfig* b = g.find_node("b");
  REQUIRE(b);
  CHECK(b->type == "test.scale");
  REQUIRE(b->node_type);
  CHECK(b->params["factor"].is_number_float());  // floats accept ints
  CHECK(b->params["factor"].get<double>() == 2.0);
  CHECK(b->params["mode"] == "linear");  // default filled in
  CHECK(b->explicit_params == std::vector<std::string>{"factor"});
  CHECK(b->param_locations.at("factor").str() == "dir/x.yaml:8:42");
  CHECK(b->cache == 0);
  CHECK(b->location.str() == "dir/x.yaml:8:3");
  REQUIRE(b->inputs.size() == 1);
  CHECK(b->inputs[0].port == "x");
  REQUIRE(b->inputs[0].from.size() == 1);
  CHECK(b->inputs[0].from[0].node == "a");
  CHECK(b->inputs[0].from[0].port == "y");
  CHECK(b->inputs[0].from[0].location.str() == "dir/x.yaml:8:58");
  const NodeConfig* total = g.find_node("total");
  REQUIRE(total);
  REQUIRE(total->inputs.size() == 1);
  REQUIRE(total->inputs[0].from.size() == 2);
  CHECK(total->inputs[0].from[0].node == "b");  // list order kept
  CHECK(total->inputs[0].from[1].node == "a");
  CHECK(total->cache == -1);
  CHECK(g.find_node("nope") == nullptr);
  REQUIRE(g.sources.size() == 2);
  CHECK(g.sources[0].name == "train");
  CHECK(g.sources[0].params["count"] == 5);
  CHECK(g.sources[0].params["sequence_length"] == 0);
  CHECK(g.find_source("test")->params["count"] == 10);
  CHECK(g.settings.on_error == OnError::Abort);
  CHECK(g.settings.threads == 3);
  CHECK(g.settings.run_source == "test");
  CHECK(g.settings.fit_source == "train");
  CHECK_FALSE(g.has_trainable());
}

TEST_CASE("the pipeline name defaults to the file stem; one source is the run source") {
  Graph g =
      load_text("sources: {data: {type: test.counter}}\nnodes: {a: {type: test.noop, inputs: {x: source.value}}}\n", {},
                "some/where/my_pipe.yaml");
  CHECK(g.name == "my_pipe");
  CHECK(g.settings.run_source == "data");
}

// Two graphs are the same pipeline: same names, types, parameters, wiring and settings.
static void check_same(const Graph& a, const Graph& b) {
  CHECK(a.name == b.name);
  CHECK(a.doc == b.doc);
  CHECK(a.vars == b.vars);
  REQUIRE(a.sources.size() == b.sources.size());
  for (std::size_t i = 0; i < a.sources.size(); ++i) {
    CHECK(a.sources[i].name == b.sources[i].name);
    CHECK(a.sources[i].type == b.sources[i].type);
    CHECK(a.sources[i].params == b.sources[i].params);
  }
  REQUIRE(a.nodes.size() == b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    const NodeConfig &x = a.nodes[i], &y = b.nodes[i];
    CHECK(x.name == y.name);
    CHECK(x.type == y.type);
    CHECK(x.params.dump() == y.params.dump());  // dump: int vs float would differ
    CHECK(x.cache == y.cache);
    REQUIRE(x.inputs.size() == y.inputs.size());
    for (std::size_t k = 0; k < x.inputs.size(); ++k) {
      CHECK(x.inputs[k].port == y.inputs[k].port);
      REQUIRE(x.inputs[k].from.size() == y.inputs[k].from.size());
      for (std::size_t m = 0; m < x.inputs[k].from.size(); ++m) {
        CHECK(x.inputs[k].from[m].node == y.inputs[k].from[m].node);
        CHECK(x.inputs[k].from[m].port == y.inputs[k].from[m].port);
      }
    }
  }
  CHECK(a.settings.on_error == b.settings.on_error);
  CHECK(a.settings.threads == b.settings.threads);
  CHECK(a.settings.run_source == b.settings.run_source);
  CHECK(a.settings.fit_source == b.settings.fit_source);
}

TEST_CASE("resolved_yaml reloads to an equal graph, strings that look like numbers included") {
  Graph g = load_text(
      "pipeline: round_trip\n"
      "doc: \"quotes \\\" and: colons\"\n"
      "vars: {v: \"8\", lit: \"$${not_a_var}\"}\n"
      "sources:\n"
      "  train: {type: test.counter, params: {count: 3}}\n"
      "  test: {type: test.counter, params: {count: 4, offset: 0.1}}\n"
      "nodes:\n"
      "  a: {type: test.scale, params: {factor: -1e-3, mode: square}, inputs: {x: source.value}}\n"
      "  f: {type: test.fail_on, params: {sample: \"007\"}, inputs: {x: a.y}}\n"
      "  g: {type: test.fail_on, params: {sample: 'true'}, inputs: {x: a.y}}\n"
      "  h: {type: test.fail_on, params: {sample: \"${v}\"}, inputs: {x: a.y}, cache: true}\n"
      "  i: {type: test.fail_on, params: {sample: \"$${x}\"}, inputs: {x: a.y}}\n"
      "  m: {type: test.mean_model, inputs: {x: f.y}}\n"
      "  s: {type: test.sum, inputs: {xs: [m.y]}}\n"
      "  u: {type: test.metric_user, params: {metric: squared}, inputs: {x: s.total}}\n"
      "settings: {threads: 2, on_error: abort}\n");
  CHECK(g.find_node("f")->params["sample"] == "007");
  CHECK(g.find_node("g")->params["sample"] == "true");
  CHECK(g.find_node("h")->params["sample"] == "8");
  CHECK(g.find_node("i")->params["sample"] == "${x}");
  CHECK(g.vars.at("lit") == "${not_a_var}");
  INFO(g.resolved_yaml);
  CHECK(g.resolved_yaml.find("resolved from pipe.yaml") != std::string::npos);
  Graph again = load_text(g.resolved_yaml, {}, "config.resolved.yaml");
  check_same(g, again);
  // And a second round trip gives the very same text (apart from the file it was read from).
  Graph third = load_text(again.resolved_yaml, {}, "config.resolved.yaml");
  CHECK(third.resolved_yaml == again.resolved_yaml);
}

TEST_CASE("odd documents give located diagnostics, never a crash") {
  const char* odd[] = {
      "",
      "~",
      "42",
      "nodes: ~\nsources: ~\n",
      "sources: {test: ~}\n",
      "sources: {test: [1]}\nnodes: {a: 5}\n",
      "sources: {test: {type: [x]}}\n",
      "sources: {test: {type: test.counter, params: ~}}\nnodes: {a: {type: test.noop, inputs: ~}}\n",
      "? [a, b]\n: c\n",
      "sources: {? {k: v} : {type: test.counter}}\n",
      "a: &x {b: *x}\n",
      "base: &b {type: test.counter}\nsources: {test: *b}\n",
      "sources: {test: {type: test.counter}}\nnodes: {a: {type: test.noop, inputs: {x: [source.value]}}}\n",
      "sources: {test: {type: test.counter}}\nnodes: {a: {type: test.noop, inputs: {x: ~}}}\n",
      "sources: {test: {type: test.counter}}\nsettings: [1]\nvars: 3\ninclude: ~\npipeline: [x]\ndoc: {a: b}\n",
      "sources: {test: {type: test.counter}}\nsettings: {threads: ~, on_error: ~, run_source: ~}\n",
      "sources: {test: {type: test.counter, params: {count: 99999999999999999999999}}}\n",
      "sources: {test: {type: test.counter, params: {count: .nan, offset: .inf}}}\n",
      "\xff\xfe garbage: [\n",
  };
  for (const char* text : odd) {
    CAPTURE(text);
    try {
      load_graph_text(text, "odd.yaml", test::test_registry());
    } catch (const ConfigErrors& e) {
      REQUIRE_FALSE(e.diagnostics().empty());
      for (const auto& d : e.diagnostics()) CHECK(d.location.file == "odd.yaml");
    } catch (const std::exception& e) {
      const std::string what = std::string("not a ConfigErrors: ") + e.what();
      FAIL_CHECK(what);
    }
  }
}

namespace {
// "Billion laughs": level k is a list of nine aliases of level k - 1 (9^levels scalars).
std::string laughs(int levels, const std::string& key) {
  std::string y = "a0: &a0 lol\n";
  for (int k = 1; k <= levels; ++k) {
    y += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int i = 0; i < 9; ++i) y += (i ? ", *a" : "*a") + std::to_string(k - 1);
    y += "]\n";
  }
  return key + ":\n  " + [&] {
    std::string indented;
    for (char c : y) indented += c == '\n' ? std::string("\n  ") : std::string(1, c);
    return indented;
  }() + "\n";
}
}  // namespace

TEST_CASE("alias expansion is bounded: a billion laughs is a located error, wherever it is written") {
  for (const std::string key : {"doc", "vars", "unknown_key"}) {
    const std::string text = laughs(10, key) + test::kOneSource;
    INFO(key);
    const auto errors = config_errors(text);
    REQUIRE_FALSE(errors.empty());
    CHECK(errors[0].rfind("pipe.yaml:", 0) == 0);
    CHECK(errors[0].find("expands to more than 1000000 nodes") != std::string::npos);
  }
  // In a parameter, too.
  std::string in_param =
      "sources:\n  test: {type: test.counter}\nnodes:\n  n:\n    type: test.noop\n"
      "    inputs: {x: source.value}\n    params:\n      junk:\n";
  for (int k = 0; k <= 10; ++k) {
    in_param += "        - &b" + std::to_string(k) + " [";
    for (int i = 0; i < 9; ++i)
      in_param += k ? std::string(i ? ", " : "") + "*b" + std::to_string(k - 1) : std::string(i ? ", x" : "x");
    in_param += "]\n";
  }
  CHECK(config_errors(in_param).at(0).find("expands to more than 1000000 nodes") != std::string::npos);
  // yaml_to_json (other YAML the framework reads) has the same bound.
  CHECK_THROWS_AS(yaml_to_json(laughs(10, "doc"), "x.yaml"), ConfigErrors);
}

TEST_CASE("aliases of a long text count its bytes; a recursive alias is refused") {
  const std::string big(1 << 20, 'x');
  std::string text = "doc: &big \"" + big + "\"\nvars:\n  v: [";
  for (int i = 0; i < 80; ++i) text += (i ? ", *big" : "*big");
  text += "]\n";
  CHECK(only_error(text).find("expands to more than 64 MiB of text") != std::string::npos);
  CHECK(only_error("doc: &a [*a, *a]\n").find("an alias inside the node it names") != std::string::npos);
}

TEST_CASE("aliases within the bounds still work") {
  Graph g = load_text(
      "sources:\n  test: &src {type: test.counter, params: {count: 3}}\n"
      "  train: *src\nsettings: {fit_source: train}\n");
  CHECK(g.find_source("train")->params["count"] == 3);
}
