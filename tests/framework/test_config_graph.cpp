// Graph validation: ports, references, edge types, cycles, unconnected inputs, sources and
// settings — each error at its exact FILE:LINE:COL, all of them reported together.
#include "test_config_helpers.h"

using namespace homesight;
using homesight::test::config_errors;
using homesight::test::load_text;
using homesight::test::only_error;

static std::string with_source(const std::string& nodes) { return std::string(test::kOneSource) + nodes; }

TEST_CASE("wiring errors, all in one report, each at the reference that is wrong") {
  const std::string text = with_source(
      "nodes:\n"                                              // 3
      "  a: {type: test.label, inputs: {x: source.value}}\n"  // 4
      "  b: {type: test.scale, inputs: {x: a.label}}\n"       // 5  Label into Number
      "  c: {type: test.scale, inputs: {xx: a.label}}\n"      // 6  unknown input port; x unconnected
      "  d: {type: test.scale, inputs: {x: aa.label}}\n"      // 7  unknown node
      "  e: {type: test.scale, inputs: {x: b.yy}}\n"          // 8  unknown output port
      "  f: {type: test.scale, inputs: {x: [b.y, d.y]}}\n"    // 9  list to a single input
      "  g: {type: test.scale, inputs: {x: b}}\n"             // 10 malformed
      "  h: {type: test.scale, inputs: {x: source.valu}}\n"   // 11 the source has no such output
      "  i: {type: test.scale, inputs: {x: test.value}}\n"    // 12 a source by name
      "  j: {type: test.scale}\n");                           // 13 unconnected
  auto errors = config_errors(text);
  REQUIRE(errors.size() == 10);
  CHECK(errors[0] == "pipe.yaml:5:37: error: input 'x' of node 'b' (test.scale) expects Number, but a.label is Label");
  CHECK(errors[1] == "pipe.yaml:6:3: error: node 'c' (test.scale): required input 'x' (Number) is not connected");
  CHECK(errors[2] == "pipe.yaml:6:34: error: node 'c' (test.scale) has no input 'xx' (did you mean 'x'?)");
  CHECK(errors[3] ==
        "pipe.yaml:7:37: error: input 'x' of node 'd' (test.scale): unknown node 'aa' (did you mean 'a'?)");
  CHECK(errors[4] == "pipe.yaml:8:37: error: node 'b' (test.scale) has no output 'yy' (did you mean 'y'?)");
  CHECK(errors[5] ==
        "pipe.yaml:9:37: error: input 'x' of node 'f' (test.scale) takes one connection, not a list (only 'multiple' "
        "inputs take lists)");
  CHECK(errors[6] ==
        "pipe.yaml:10:37: error: malformed reference 'b' in input 'x' of node 'g' (test.scale): expected NODE.PORT, "
        "e.g. source.value or other_node.port");
  CHECK(errors[7] ==
        "pipe.yaml:11:37: error: input 'x' of node 'h' (test.scale): source 'test' (test.counter) has no output 'valu' "
        "(did you mean 'value'?)");
  CHECK(errors[8] ==
        "pipe.yaml:12:37: error: input 'x' of node 'i' (test.scale) names source 'test': nodes read the current source "
        "as 'source.value'");
  CHECK(errors[9] == "pipe.yaml:13:3: error: node 'j' (test.scale): required input 'x' (Number) is not connected");
}

TEST_CASE("malformed references in every shape") {
  auto errors =
      config_errors(with_source("nodes:\n"
                                "  a: {type: test.noop, inputs: {x: source.value}}\n"
                                "  s: {type: test.sum, inputs: {xs: [a.y, a.y.z, 1x.y, {k: v}]}}\n"  // 5
                                "  t: {type: test.noop, inputs: {x: {a: y}}}\n"                      // 6
                                "  u: {type: test.noop, inputs: [a.y]}\n"));                         // 7
  REQUIRE(errors.size() == 5);
  CHECK(errors[0] ==
        "pipe.yaml:5:42: error: malformed reference 'a.y.z' in input 'xs' of node 's' (test.sum): expected NODE.PORT, "
        "e.g. source.value or other_node.port");
  CHECK(errors[1] ==
        "pipe.yaml:5:49: error: malformed reference '1x.y' in input 'xs' of node 's' (test.sum): expected NODE.PORT, "
        "e.g. source.value or other_node.port");
  CHECK(errors[2] ==
        "pipe.yaml:5:55: error: malformed reference a map in input 'xs' of node 's' (test.sum): expected NODE.PORT, "
        "e.g. source.value or other_node.port");
  CHECK(errors[3] ==
        "pipe.yaml:6:36: error: input 'x' of node 't' (test.noop): expected NODE.PORT (e.g. source.value), not a map");
  CHECK(errors[4] ==
        "pipe.yaml:7:32: error: node 'u' (test.noop): 'inputs' is a map of port: NODE.PORT (e.g. {x: source.value}), "
        "not a list");
}

TEST_CASE("multiple inputs take a list or one reference; optional inputs may stay unconnected") {
  Graph g =
      load_text(with_source("nodes:\n"
                            "  a: {type: test.noop, inputs: {x: source.value}}\n"
                            "  one: {type: test.sum, inputs: {xs: a.y}}\n"
                            "  two: {type: test.sum, inputs: {xs: [a.y, one.total]}}\n"
                            "  add: {type: test.add, inputs: {a: two.total}}\n"
                            "  sink: {type: test.collect, inputs: {x: add.sum}}\n"));
  REQUIRE(g.find_node("one")->inputs.size() == 1);
  CHECK(g.find_node("one")->inputs[0].from.size() == 1);
  CHECK(g.find_node("two")->inputs[0].from.size() == 2);
  REQUIRE(g.find_node("add")->inputs.size() == 1);  // b is optional and unconnected
  CHECK(g.find_node("add")->inputs[0].port == "a");
}

TEST_CASE("a node without outputs cannot be read from") {
  auto e =
      only_error(with_source("nodes:\n"
                             "  sink: {type: test.collect, inputs: {x: source.value}}\n"
                             "  after: {type: test.noop, inputs: {x: sink.y}}\n"));
  CHECK(e == "pipe.yaml:5:40: error: node 'sink' (test.collect) has no output 'y'; it has no outputs");
}

TEST_CASE("cycles are named in dataflow order, at the first node's key, once each") {
  auto errors = config_errors(
      with_source("nodes:\n"                                          // 3
                  "  c: {type: test.noop, inputs: {x: b.y}}\n"        // 4
                  "  a: {type: test.noop, inputs: {x: c.y}}\n"        // 5
                  "  b: {type: test.noop, inputs: {x: a.y}}\n"        // 6
                  "  after: {type: test.noop, inputs: {x: a.y}}\n"    // 7  downstream of the cycle: not an error
                  "  self: {type: test.noop, inputs: {x: self.y}}\n"  // 8
                  "  p: {type: test.add, inputs: {a: source.value, b: q.sum}}\n"  // 9
                  "  q: {type: test.add, inputs: {a: p.sum}}\n"));                // 10
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] == "pipe.yaml:4:3: error: cycle: c -> a -> b -> c");
  CHECK(errors[1] == "pipe.yaml:8:3: error: cycle: self -> self");
  CHECK(errors[2] == "pipe.yaml:9:3: error: cycle: p -> q -> p");
}

TEST_CASE("nodes with an unknown type still take part in wiring checks without follow-up noise") {
  auto errors = config_errors(
      with_source("nodes:\n"
                  "  a: {type: test.nope, inputs: {x: source.value}}\n"  // 4
                  "  b: {type: test.noop, inputs: {x: a.whatever}}\n"    // 5: a's ports are unknown: no error
                  "  c: {type: test.noop, inputs: {x: zz.y}}\n"));       // 6
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "pipe.yaml:4:13: error: node 'a': unknown node type 'test.nope' (did you mean 'test.noop'?)");
  CHECK(errors[1] == "pipe.yaml:6:36: error: input 'x' of node 'c' (test.noop): unknown node 'zz'");
}

TEST_CASE("every source must provide each source port the nodes read, with the same type") {
  auto errors = config_errors(
      "sources:\n"
      "  train: {type: test.counter}\n"
      "  test: {type: test.counter}\n"
      "nodes:\n"
      "  a: {type: test.noop, inputs: {x: source.label}}\n");  // 5
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] ==
        "pipe.yaml:5:36: error: input 'x' of node 'a' (test.noop): source 'train' (test.counter) has no output "
        "'label'; its outputs are: value");
  CHECK(errors[1] ==
        "pipe.yaml:5:36: error: input 'x' of node 'a' (test.noop): source 'test' (test.counter) has no output "
        "'label'; its outputs are: value");
}

TEST_CASE("fit_every: an int >= 1 on trainable nodes only, kept in the resolved pipeline") {
  auto errors =
      config_errors(with_source("nodes:\n"                                                                     // 3
                                "  a: {type: test.noop, inputs: {x: source.value}, fit_every: 2}\n"            // 4
                                "  m: {type: test.mean_model, inputs: {x: source.value}, fit_every: 0}\n"      // 5
                                "  n: {type: test.mean_model, inputs: {x: source.value}, fit_every: often}\n"  // 6
                                "settings: {fit_source: test}\n"));
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] == "pipe.yaml:4:62: error: node 'a': 'fit_every' applies to trainable nodes, and test.noop is not");
  CHECK(errors[1] == "pipe.yaml:5:68: error: node 'm': 'fit_every' is an int from 1 to 1000000, not int 0");
  CHECK(errors[2] == "pipe.yaml:6:68: error: node 'n': 'fit_every' is an int from 1 to 1000000, not string \"often\"");
  const Graph g =
      load_text(with_source("nodes:\n  m: {type: test.mean_model, inputs: {x: source.value}, fit_every: 10}\n"
                            "settings: {fit_source: test}\n"));
  CHECK(g.nodes[0].fit_every == 10);
  CHECK(g.resolved_yaml.find("fit_every: 10") != std::string::npos);
}

TEST_CASE("settings: values checked, unknown keys, sources to run and fit") {
  SUBCASE("bad values and keys") {
    auto errors =
        config_errors(with_source("nodes: {a: {type: test.noop, inputs: {x: source.value}, cache: maybe}}\n"  // 3
                                  "settings:\n"                                                               // 4
                                  "  on_error: skp\n"                                                         // 5
                                  "  threads: 0\n"                                                            // 6
                                  "  thread: 2\n"                                                             // 7
                                  "  run_source: tst\n"                                                       // 8
                                  "  fit_source: [a]\n"));                                                    // 9
    REQUIRE(errors.size() == 6);
    CHECK(errors[0] == "pipe.yaml:3:64: error: node 'a': 'cache' is true or false, not string \"maybe\"");
    CHECK(errors[1] ==
          "pipe.yaml:5:13: error: settings.on_error must be skip or abort, not \"skp\" (did you mean 'skip'?)");
    CHECK(errors[2] == "pipe.yaml:6:12: error: settings.threads must be an int from 1 to 256, not int 0");
    CHECK(
        errors[3] ==
        "pipe.yaml:7:3: error: unknown settings key 'thread' (did you mean 'threads'?); valid keys: on_error, threads, "
        "run_source, fit_source");
    CHECK(errors[4] ==
          "pipe.yaml:8:15: error: settings.run_source: no source named 'tst' (did you mean 'test'?) (sources: test)");
    CHECK(errors[5] == "pipe.yaml:9:15: error: settings.fit_source is a name, not a list");
  }
  SUBCASE("a trainable node needs the fit source") {
    auto e = only_error(with_source("nodes:\n  m: {type: test.mean_model, inputs: {x: source.value}}\n"));
    CHECK(e ==
          "pipe.yaml:4:3: error: node 'm' (test.mean_model) is trainable, but there is no fit source 'train': add a "
          "source named 'train' or set settings.fit_source (sources: test)");
    Graph g =
        load_text(with_source("nodes:\n  m: {type: test.mean_model, inputs: {x: source.value}}\n"
                              "settings: {fit_source: test}\n"));
    CHECK(g.has_trainable());
    CHECK(g.settings.fit_source == "test");
  }
  SUBCASE("no source named test and several sources: say which to run") {
    auto e = only_error(
        "sources:\n  a: {type: test.counter}\n  b: {type: test.counter}\nnodes: {n: {type: test.noop, inputs: {x: "
        "source.value}}}\n");
    CHECK(e ==
          "pipe.yaml:1:1: error: which source does the run stream? There is no source named 'test'; set "
          "settings.run_source (sources: a, b)");
    Graph g = load_text(
        "sources:\n  a: {type: test.counter}\n  b: {type: test.counter}\nnodes: {n: {type: test.noop, inputs: {x: "
        "source.value}}}\nsettings: {run_source: b}\n");
    CHECK(g.settings.run_source == "b");
  }
  SUBCASE("no sources at all") {
    auto e = only_error("nodes: {}\n");
    CHECK(e ==
          "pipe.yaml:1:1: error: the pipeline has no sources: add a 'sources:' map, e.g. `sources: {test: {type: "
          "io.pcd}}`");
  }
}

TEST_CASE("nodes and sources sections must be maps") {
  auto errors = config_errors("sources: [a]\nnodes:\n  - a: {type: test.noop}\n");
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] ==
        "pipe.yaml:1:1: error: the pipeline has no sources: add a 'sources:' map, e.g. `sources: {test: {type: "
        "io.pcd}}`");
  CHECK(errors[1] ==
        "pipe.yaml:1:10: error: 'sources' is a map of name: stanza (e.g. `test: {type: io.pcd}`), not a list");
  CHECK(errors[2] ==
        "pipe.yaml:3:3: error: 'nodes' is a map of name: stanza (e.g. `scaled: {type: test.scale, inputs: {x: "
        "source.value}}`), not a list");
}
