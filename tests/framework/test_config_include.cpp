// include: merging files (the includer wins), locations inside included files, include
// cycles, missing files. Uses the real fixture files in tests/fixtures/pipelines/config/.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "test_config_helpers.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

// Fixture paths are relative to the source tree, as a user would type them.
const std::string kDir = "tests/fixtures/pipelines/config/";

struct InSourceDir {
  fs::path old = fs::current_path();
  InSourceDir() { fs::current_path(test::source_dir()); }
  ~InSourceDir() { fs::current_path(old); }
};

std::vector<std::string> file_errors(const std::string& file, const LoadOptions& options = {}) {
  try {
    load_graph(kDir + file, test::test_registry(), options);
  } catch (const ConfigErrors& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.str());
    return out;
  }
  return {};
}

}  // namespace

TEST_CASE("includes are merged: vars and settings of the including file win, nodes keep file order") {
  InSourceDir here;
  Graph g = load_graph(kDir + "main.yaml", test::test_registry());
  CHECK(g.name == "merged");
  CHECK(g.doc == "counts, scales, sums");
  CHECK(g.file == kDir + "main.yaml");
  // factor: include/sources.yaml says 2, include/nodes.yaml 3, main.yaml 4: main wins.
  CHECK(g.vars.at("factor") == "4");
  CHECK(g.vars.at("count") == "5");
  CHECK(g.vars.at("origin") == "deep");
  CHECK(g.settings.threads == 3);                // main.yaml over include/sources.yaml
  CHECK(g.settings.on_error == OnError::Abort);  // only include/sources.yaml sets it
  REQUIRE(g.sources.size() == 2);
  CHECK(g.find_source("train")->params["count"] == 5);  // `${count}`, typed as the int it is
  CHECK(g.find_source("test")->params["count"] == 7);
  REQUIRE(g.nodes.size() == 4);
  CHECK(g.nodes[0].name == "deep");  // include/deeper/deep.yaml comes before what includes it
  CHECK(g.nodes[1].name == "scaled");
  CHECK(g.nodes[2].name == "total");
  CHECK(g.nodes[3].name == "tagged");
  const NodeConfig* scaled = g.find_node("scaled");
  CHECK(scaled->params["factor"].get<double>() == 4.0);
  // Locations point into the file where the text was written.
  CHECK(scaled->location.str() == kDir + "include/nodes.yaml:4:3");
  CHECK(scaled->param_locations.at("factor").str() == kDir + "include/nodes.yaml:7:15");
  CHECK(g.find_node("deep")->location.str() == kDir + "include/deeper/deep.yaml:3:3");
  // ${here} is the directory of the file that says it; other vars come from anywhere.
  const std::string deep_dir = fs::absolute(kDir + "include/deeper").lexically_normal().string();
  CHECK(g.find_node("deep")->params["sample"] == deep_dir);
  CHECK(g.find_node("tagged")->params["sample"] == "main-deep");
}

TEST_CASE("the resolved config of an included pipeline stands alone") {
  InSourceDir here;
  Graph g = load_graph(kDir + "main.yaml", test::test_registry());
  CHECK(g.resolved_yaml.find("include:") == std::string::npos);
  Graph again = load_graph_text(g.resolved_yaml, "elsewhere/config.resolved.yaml", test::test_registry());
  REQUIRE(again.nodes.size() == g.nodes.size());
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    CHECK(again.nodes[i].name == g.nodes[i].name);
    CHECK(again.nodes[i].params.dump() == g.nodes[i].params.dump());
  }
  CHECK(again.settings.threads == 3);
  CHECK(again.name == "merged");
}

TEST_CASE("errors inside an included file are located there; a duplicate across files at the second") {
  InSourceDir here;
  auto errors = file_errors("bad_main.yaml");
  REQUIRE(errors.size() == 5);
  // Main file first, then the included one.
  CHECK(errors[0] == kDir + "bad_main.yaml:5:3: error: duplicate node name 'scaled' (first defined at " + kDir +
                         "include/bad.yaml:7:3)");
  CHECK(errors[1] == kDir +
                         "include/bad.yaml:1:1: error: 'pipeline' (the pipeline's name) may only be set in the main "
                         "file, not in an included one");
  CHECK(errors[2] == kDir +
                         "include/bad.yaml:5:14: error: node 'oops' (test.scale) has no parameter 'factr' (did you "
                         "mean 'factor'?)");
  // Only the unknown variable: the enum check of the unsubstituted text would just repeat it.
  CHECK(errors[3] == kDir +
                         "include/bad.yaml:5:30: error: unknown variable 'nope' (define it under 'vars:' or pass --var "
                         "nope=VALUE)");
  CHECK(errors[4] == kDir +
                         "include/bad.yaml:6:17: error: input 'x' of node 'oops' (test.scale): unknown node 'scald' "
                         "(did you mean 'scaled'?)");
}

TEST_CASE("an include cycle names the files in order") {
  InSourceDir here;
  auto errors = file_errors("cycle_a.yaml");
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == kDir + "include/cycle_b.yaml:1:10: error: include cycle: " + kDir + "cycle_a.yaml -> " + kDir +
                         "include/cycle_b.yaml -> " + kDir + "cycle_a.yaml");
}

TEST_CASE("a missing include is reported at its name; a missing pipeline file too") {
  InSourceDir here;
  auto errors = file_errors("missing_include.yaml");
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].rfind(kDir + "missing_include.yaml:2:5: error: cannot read included file '" + kDir +
                            "include/not_there.yaml' (no such file: /",
                        0) == 0);
  auto none = file_errors("no_such_pipeline.yaml");
  REQUIRE(none.size() == 1);
  CHECK(none[0] ==
        kDir + "no_such_pipeline.yaml: error: cannot load pipeline '" + kDir + "no_such_pipeline.yaml': no such file");
}

TEST_CASE("include from text: relative to the fake path's directory; a list or a single name") {
  InSourceDir here;
  Graph g = load_graph_text(
      "include: include/sources.yaml\n"
      "nodes: {a: {type: test.noop, inputs: {x: source.value}}}\n",
      kDir + "virtual.yaml", test::test_registry());
  CHECK(g.sources.size() == 2);
  CHECK(g.name == "virtual");
  auto bad = test::config_errors("include: {a: b}\nsources: {test: {type: test.counter}}\n");
  REQUIRE(bad.size() == 1);
  CHECK(bad[0] == "pipe.yaml:1:10: error: 'include' takes a file name or a list of file names, not a map");
}

TEST_CASE("includes are bounded: special files, directories, huge files and include explosions are located errors") {
  test::TempDir tmp("homesight-include");
  auto errors_of = [&](const std::string& main) {
    test::write_file(tmp / "main.yaml", main);
    try {
      load_graph(tmp / "main.yaml", test::test_registry(), {});
    } catch (const ConfigErrors& e) {
      std::vector<std::string> out;
      for (const auto& d : e.diagnostics()) out.push_back(d.str());
      return out;
    }
    return std::vector<std::string>{};
  };
  const std::string tail = "sources:\n  test: {type: test.counter}\n";
  auto e = errors_of("include: /dev/zero\n" + tail);
  REQUIRE(e.size() == 1);
  CHECK(e[0].find("main.yaml:1:10: error: cannot read included file '/dev/zero': it is not a regular file") !=
        std::string::npos);
  e = errors_of("include: " + tmp.path() + "\n" + tail);
  REQUIRE(e.size() == 1);
  CHECK(e[0].find("it is a directory") != std::string::npos);
  {
    std::ofstream(tmp / "huge.yaml") << "doc: x\n";
    fs::resize_file(tmp / "huge.yaml", std::uintmax_t(17) << 20);  // sparse: costs no disk
  }
  e = errors_of("include: huge.yaml\n" + tail);
  REQUIRE(e.size() == 1);
  CHECK(e[0].find("more than the 16 MiB a pipeline file may have") != std::string::npos);
  // Each level includes the next one twice: 2^12 includes of a few files.
  for (int k = 0; k < 12; ++k)
    test::write_file(tmp / ("l" + std::to_string(k) + ".yaml"),
                     "include: [l" + std::to_string(k + 1) + ".yaml, l" + std::to_string(k + 1) + ".yaml]\n");
  test::write_file(tmp / "l12.yaml", "doc: leaf\n");
  e = errors_of("include: l0.yaml\n" + tail);
  REQUIRE_FALSE(e.empty());
  CHECK(e[0].find("more than 1000 pipeline files") != std::string::npos);
  // The main file itself: a FIFO is refused, not waited on.
  REQUIRE(::mkfifo((tmp / "fifo.yaml").c_str(), 0600) == 0);
  try {
    load_graph(tmp / "fifo.yaml", test::test_registry(), {});
    FAIL("loaded a FIFO");
  } catch (const ConfigErrors& err) {
    CHECK(err.diagnostics().at(0).message.find("not a regular file") != std::string::npos);
  }
}
