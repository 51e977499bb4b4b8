// ${var} substitution (typed, nested, escaped, built-ins, cycles, unknown names), --var
// overrides and --set parameter overrides, checked exactly like the file.
#include <filesystem>

#include "test_config_helpers.h"

using namespace homesight;
using homesight::test::config_errors;
using homesight::test::load_text;
using homesight::test::only_error;

namespace fs = std::filesystem;

TEST_CASE("a scalar that is exactly ${x} takes x's YAML type; anything else becomes a string") {
  Graph g = load_text(
      "vars: {bins: 8, f: 2.5, word: square, quoted: \"9\", inner: \"${bins}\", nested: \"${f}\"}\n"
      "sources: {test: {type: test.counter, params: {count: \"${bins}\"}}}\n"
      "nodes:\n"
      "  a: {type: test.scale, params: {factor: \"${f}\", mode: \"${word}\"}, inputs: {x: source.value}}\n"
      "  b: {type: test.fail_on, params: {sample: \"${bins}\"}, inputs: {x: a.y}}\n"
      "  c: {type: test.fail_on, params: {sample: \"n${bins}-${word}\"}, inputs: {x: a.y}}\n"
      "  d: {type: test.fail_on, params: {sample: \"$${bins}\"}, inputs: {x: a.y}}\n"
      "  e: {type: test.fail_on, params: {sample: \"${quoted}\"}, inputs: {x: a.y}}\n"
      "  f:\n"
      "    type: test.scale\n"
      "    params:\n"
      "      factor: ${bins}\n"  // block context: no quotes needed
      "    inputs: {x: a.y}\n");
  CHECK(g.find_source("test")->params["count"] == 8);
  CHECK(g.find_source("test")->params["count"].is_number_integer());
  CHECK(g.find_node("a")->params["factor"].get<double>() == 2.5);
  CHECK(g.find_node("a")->params["mode"] == "square");
  CHECK(g.find_node("b")->params["sample"] == "8");
  CHECK(g.find_node("c")->params["sample"] == "n8-square");
  CHECK(g.find_node("d")->params["sample"] == "${bins}");  // $${ escapes
  CHECK(g.find_node("e")->params["sample"] == "9");
  CHECK(g.find_node("f")->params["factor"].get<double>() == 8.0);
  CHECK(g.vars.at("bins") == "8");
  CHECK(g.vars.at("inner") == "8");
  CHECK(g.vars.at("nested") == "2.5");
}

TEST_CASE("typed substitution: the var's own type decides; a mixed scalar is a string") {
  auto errors = config_errors(
      "vars: {n: \"8\", m: 8}\n"
      "sources:\n"
      "  test: {type: test.counter, params: {count: \"${n}\"}}\n"    // 3: n is the string "8"
      "  train: {type: test.counter, params: {count: \"1${m}\"}}\n"  // 4: "18" is a string
      "  val: {type: test.counter, params: {count: \"${m}\"}}\n");   // 5: m is the int 8
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "pipe.yaml:3:46: error: parameter 'count' of test.counter expects int, got string \"8\"");
  CHECK(errors[1] == "pipe.yaml:4:47: error: parameter 'count' of test.counter expects int, got string \"18\"");
}

TEST_CASE("vars may use vars, typed through the chain") {
  Graph g = load_text(
      "vars: {a: \"${b}/x\", b: \"${c}\", c: root, n: \"${m}\", m: 3}\n"
      "sources: {test: {type: test.counter, params: {count: \"${n}\"}}}\n"
      "nodes: {f: {type: test.fail_on, params: {sample: \"${a}\"}, inputs: {x: source.value}}}\n");
  CHECK(g.find_node("f")->params["sample"] == "root/x");
  CHECK(g.find_source("test")->params["count"] == 3);
}

TEST_CASE("built-ins: ${pipeline_dir} is the main file's absolute directory, ${here} the writing file's") {
  Graph g = load_text(
      "vars: {data: \"${pipeline_dir}/../data\"}\n"
      "sources: {test: {type: test.counter}}\n"
      "nodes:\n"
      "  a: {type: test.fail_on, params: {sample: \"${data}\"}, inputs: {x: source.value}}\n"
      "  b: {type: test.fail_on, params: {sample: \"${here}\"}, inputs: {x: source.value}}\n",
      {}, "some/dir/p.yaml");
  const std::string dir = (fs::current_path() / "some/dir").lexically_normal().string();
  CHECK(g.find_node("a")->params["sample"] == dir + "/../data");
  CHECK(g.find_node("b")->params["sample"] == dir);
}

TEST_CASE("unknown variables, cycles, unterminated references, bad var definitions") {
  auto errors = config_errors(
      "vars:\n"                                                                                 // 1
      "  bins: 8\n"                                                                             // 2
      "  a: \"${b}\"\n"                                                                         // 3
      "  b: \"x${a}\"\n"                                                                        // 4
      "  here: 1\n"                                                                             // 5
      "  lst: [1]\n"                                                                            // 6
      "  2bad: 1\n"                                                                             // 7
      "sources: {test: {type: test.counter, params: {count: \"${bns}\"}}}\n"                    // 8
      "nodes:\n"                                                                                // 9
      "  n: {type: test.fail_on, params: {sample: \"${a}\"}, inputs: {x: source.value}}\n"      // 10
      "  m: {type: test.fail_on, params: {sample: \"${bins\"}, inputs: {x: source.value}}\n");  // 11
  REQUIRE(errors.size() == 6);
  CHECK(errors[0] == "pipe.yaml:3:6: error: variable cycle: a -> b -> a");
  CHECK(errors[1] == "pipe.yaml:5:3: error: 'here' is a built-in variable and cannot be redefined");
  CHECK(errors[2] == "pipe.yaml:6:8: error: variable 'lst' must be a scalar (a string or a number), not a list");
  CHECK(errors[3] ==
        "pipe.yaml:7:3: error: invalid variable name '2bad' (letters, digits and '_', not starting with a digit)");
  CHECK(errors[4] ==
        "pipe.yaml:8:54: error: unknown variable 'bns' (did you mean 'bins'?) (define it under 'vars:' or pass --var "
        "bns=VALUE)");
  CHECK(errors[5] == "pipe.yaml:11:44: error: unterminated '${' in \"${bins\" (write '$${' for a literal '${')");
}

TEST_CASE("--var overrides a file's vars (typed like YAML) and may add new ones") {
  LoadOptions o;
  o.vars = {"bins=3", "extra=hello"};
  Graph g = load_text(
      "vars: {bins: 8}\n"
      "sources: {test: {type: test.counter, params: {count: \"${bins}\"}}}\n"
      "nodes: {f: {type: test.fail_on, params: {sample: \"${extra}\"}, inputs: {x: source.value}}}\n",
      o);
  CHECK(g.find_source("test")->params["count"] == 3);
  CHECK(g.find_node("f")->params["sample"] == "hello");
  CHECK(g.vars.at("bins") == "3");

  LoadOptions bad;
  bad.vars = {"novalue", "pipeline_dir=/x"};
  auto errors = config_errors(test::kOneSource, bad);
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "--var novalue: error: expected --var NAME=VALUE");
  CHECK(errors[1] == "--var pipeline_dir=/x: error: 'pipeline_dir' is a built-in variable and cannot be redefined");
}

TEST_CASE("--set overrides node and source parameters, checked like the file") {
  const std::string text = std::string(test::kOneSource) +
                           "vars: {f: 7}\n"
                           "nodes:\n"
                           "  scaled: {type: test.scale, params: {factor: 2}, inputs: {x: source.value}}\n"
                           "  plain: {type: test.scale, inputs: {x: scaled.y}}\n";
  SUBCASE("values") {
    LoadOptions o;
    o.sets = {"scaled.factor=2.5", "plain.mode=square", "test.count=3", "plain.factor=${f}"};
    Graph g = load_text(text, o);
    CHECK(g.find_node("scaled")->params["factor"].get<double>() == 2.5);
    CHECK(g.find_node("plain")->params["mode"] == "square");
    CHECK(g.find_node("plain")->params["factor"].get<double>() == 7.0);
    CHECK(g.find_node("plain")->explicit_params == std::vector<std::string>{"factor", "mode"});
    CHECK(g.find_node("plain")->param_locations.at("mode").str() == "--set plain.mode=square");
    CHECK(g.find_source("test")->params["count"] == 3);
    CHECK(g.find_source("test")->explicit_params == std::vector<std::string>{"count"});
    // The override is part of the resolved config.
    Graph again = load_text(g.resolved_yaml);
    CHECK(again.find_node("scaled")->params["factor"].get<double>() == 2.5);
  }
  SUBCASE("errors, in the order the options were given") {
    LoadOptions o;
    o.sets = {"scaled.factr=2", "scaled.factor=abc", "plain.factor=5000", "plain.mode=cube", "scaledd.factor=1",
              "nodot=1",        "scaled.factor",     "test.count=-2",     "test.count=[1"};
    auto errors = config_errors(text, o);
    REQUIRE(errors.size() == 9);
    CHECK(errors[0] ==
          "--set scaled.factr=2: error: node 'scaled' (test.scale) has no parameter 'factr' (did you mean "
          "'factor'?)");
    CHECK(errors[1] ==
          "--set scaled.factor=abc: error: parameter 'factor' of test.scale expects float, got string \"abc\"");
    CHECK(errors[2] ==
          "--set plain.factor=5000: error: parameter 'factor' of test.scale must be in [-1000, 1000], got 5000");
    CHECK(errors[3] ==
          "--set plain.mode=cube: error: parameter 'mode' of test.scale must be one of linear, square; got "
          "\"cube\"");
    CHECK(errors[4] == "--set scaledd.factor=1: error: no node or source named 'scaledd' (did you mean 'scaled'?)");
    CHECK(errors[5] == "--set nodot=1: error: expected --set NODE.PARAM=VALUE (NODE is a node or a source)");
    CHECK(errors[6] == "--set scaled.factor: error: expected --set NODE.PARAM=VALUE (NODE is a node or a source)");
    CHECK(errors[7] == "--set test.count=-2: error: parameter 'count' of test.counter must be >= 0, got -2");
    CHECK(errors[8].rfind("--set test.count=[1: error: the value is not valid YAML: YAML syntax error: ", 0) == 0);
  }
}

TEST_CASE("variables are bounded: doubling text, nesting depth and count are located errors") {
  std::string doubling = "vars:\n  v0: xxxxxxxx\n";
  for (int i = 1; i <= 20; ++i)
    doubling += "  v" + std::to_string(i) + ": ${v" + std::to_string(i - 1) + "}${v" + std::to_string(i - 1) + "}\n";
  doubling += "sources:\n  test: {type: test.counter}\n";
  const auto e = config_errors(doubling);
  REQUIRE_FALSE(e.empty());
  CHECK(e[0].find("pipe.yaml:") == 0);
  CHECK(e[0].find("longer than 1 MiB") != std::string::npos);

  std::string chain = "vars:\n  c0: end\n";
  for (int i = 1; i <= 150; ++i) chain += "  c" + std::to_string(i) + ": ${c" + std::to_string(i - 1) + "}\n";
  chain +=
      "sources:\n  test: {type: test.counter, params: {count: 1}}\nnodes:\n"
      "  n: {type: test.fail_on, params: {sample: \"${c150}\"}, inputs: {x: source.value}}\n";
  const auto c = config_errors(chain);
  REQUIRE_FALSE(c.empty());
  CHECK(c[0].find("nested more than 100 variables deep") != std::string::npos);

  std::string many = "vars:\n";
  for (int i = 0; i <= 100000; ++i) many += "  m" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  many += "sources:\n  test: {type: test.counter}\n";
  CHECK(only_error(many).find("pipe.yaml:100002:3: error: more than 100000 variables") == 0);
}

TEST_CASE("100,000 variables, each using the one before, resolve (in linear time)") {
  std::string text = "vars:\n  w0: 1\n";
  for (int i = 1; i < 100000; ++i)
    text += "  w" + std::to_string(i) + ": ${w" + std::to_string(i % 50 ? i - 1 : 0) + "}\n";
  text += "sources:\n  test: {type: test.counter, params: {count: \"${w99999}\"}}\n";
  Graph g = load_text(text);
  CHECK(g.find_source("test")->params["count"] == 1);
  CHECK(g.vars.size() == 100000);
}
