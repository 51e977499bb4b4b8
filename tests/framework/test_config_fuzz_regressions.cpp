// Inputs found by fuzz/fuzz_graph_loader.cpp (scripts/fuzz.sh), minimised: each once escaped the
// loader as something other than located ConfigErrors (or crashed it) and must now be one
// located diagnostic.
#include <string>

#include "test_config_helpers.h"

using namespace homesight;
using namespace homesight::test;

TEST_CASE("fuzz: a parameter value that is not UTF-8 is a located error, not a JSON exception") {
  // crash-eb73c5c1: `mode: "\xd2{nope}"` reached Json::dump() in the "must be one of" message,
  // which threw nlohmann's type_error 316 out of load_graph_text.
  const std::string text =
      std::string(kOneSource) +
      "nodes:\n  s: {type: test.scale, inputs: {x: source.value}, params: {mode: \"\xd2{nope}\"}}\n";
  CHECK(only_error(text) == "pipe.yaml:4:68: error: not valid UTF-8 (byte 0xD2): pipeline files are UTF-8 text");
}

TEST_CASE("fuzz: overlong, surrogate and truncated UTF-8 sequences are refused; valid UTF-8 is kept") {
  for (const char* bad : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82", "\xff"}) {
    CAPTURE(bad);
    const std::string text = std::string(kOneSource) + "doc: \"x" + bad + "\"\n";
    CHECK(only_error(text).find("pipe.yaml:3:8: error: not valid UTF-8") == 0);
  }
  const Graph g = load_text(std::string(kOneSource) + "doc: \"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"\n");
  CHECK(g.doc == "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
}

TEST_CASE("fuzz: NUL and other control characters are located errors (yaml-cpp took them for UTF-32)") {
  // crash-cf3eba86 (minimised): "i\0\0\0<de: ..." was decoded as UTF-32LE into invalid UTF-8, and
  // describing the resulting top-level scalar threw nlohmann's type_error 316.
  CHECK(only_error(std::string("i\0\0\0<de: x\n", 11)) ==
        "pipe.yaml:1:2: error: control character 0x00 is not allowed in YAML");
  CHECK(only_error(std::string(kOneSource) + "doc: a\x01"
                                             "b\n") ==
        "pipe.yaml:3:7: error: control character 0x01 is not allowed in YAML");
  CHECK(config_errors(std::string(kOneSource) + "doc: \"a\tb\"\r\n").empty());  // tab and CR are fine
}

TEST_CASE("fuzz: a YAML escape outside Unicode is a located error") {
  for (const char* esc : {"\\UDEADBEEF", "\\ud800"}) {
    CAPTURE(esc);
    const auto e = only_error(std::string(kOneSource) + "doc: \"" + esc + "\"\n");
    CHECK(e.find("pipe.yaml:3:") == 0);
    CHECK(e.find("invalid unicode") != std::string::npos);
  }
}

TEST_CASE("fuzz: --set and --var values that are not UTF-8 are located errors") {
  LoadOptions o;
  o.sets = {"test.count=\"\xd2\""};
  o.vars = {"x=\xd2"};
  const auto errors = config_errors(kOneSource, o);
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "--var x=?: error: not valid UTF-8 text");
  CHECK(errors[1] == "--set test.count=\"?\": error: not valid UTF-8 text");
}
