// `homesight report` (framework/src/report/): escaping, base64, CSV, the plots, the pipeline
// graph, the sections of a run directory's report (a fixture written here, and a real run of the
// test plugin), a sweep directory's report, and the errors for bad input.
#include <filesystem>

#include "homesight/error.h"
#include "report/html.h"
#include "report/inputs.h"
#include "report/pipeline_graph.h"
#include "report/plots.h"
#include "report/report.h"
#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

// An 8×8 PNG.
const std::string kPng(
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x08\x00\x00\x00\x08\x08\x02\x00\x00"
    "\x00\x4b\x6d\x29\xdc\x00\x00\x00\x11\x49\x44\x41\x54\x78\xda\x63\x38\xa1\xa1\x81\x15\x31\x0c\x2d\x09\x00\x82\x5d"
    "\x46\x01\x17\x62\x89\x75\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
    74);

const char* kEvilName = "<script>alert(1)</script> & \"chair\"";

// A run directory as `homesight run` writes it for a recognition pipeline with a semantic map,
// one failed sample and an object whose name tries to inject HTML.
void write_fixture_run(const std::string& dir) {
  test::write_file(dir + "/config.resolved.yaml", R"(pipeline: fixture
doc: "a fixture <b>run</b>"
sources:
  test: {type: io.simulator, params: {preset: online}}
nodes:
  segment: {type: segmentation.geometric, inputs: {frame: source.frame}}
  knn: {type: classifiers.knn, inputs: {frame: source.frame, segments: segment.segments}}
  vote: {type: fusion.majority, inputs: {scores: [knn.scores, knn.scores]}}
  rec: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: vote.scores}}
  map: {type: map.semantic, inputs: {frame: source.frame}}
settings: {run_source: test, fit_source: test}
)");
  Json rec = {{"candidates", 10},
              {"views", 8},
              {"recall", 0.75},
              {"strict_recall", 0.625},
              {"micro", {{"precision", 0.6}, {"recall", 0.75}}},
              {"macro", {{"precision", nullptr}, {"recall", 0.7}}},
              {"pr_area", 0.5625},
              {"per_label", {{"cup", {{"tp", 3}, {"fp", 1}, {"fn", 1}, {"precision", 0.75}, {"recall", 0.75}}}}},
              {"per_object", {{"cup", {{"views", 4}, {"right", 3}, {"recall", 0.75}}}}},
              {"confusion",
               {{"rows", {"cup", kEvilName}},
                {"columns", {"cup", kEvilName, "tie", "unknown"}},
                {"counts", {{3, 1, 0, 0}, {0, 3, 1, 0}}}}},
              {"pr_curve",
               {{{"threshold", 0.9}, {"precision", 1.0}, {"recall", 0.25}},
                {{"threshold", 0.5}, {"precision", 0.75}, {"recall", 0.75}}}},
              {"map", {{{"sequence", "s1"}, {"id", 0}, {"label", "cup"}, {"truth", "cup"}, {"correct", true}}}}};
  Json results = {
      {"pipeline", "fixture"},
      {"samples", 4},
      {"failed", 1},
      {"interrupted", false},
      {"nodes",
       {{"segment",
         {{"frames", 4},
          {"warnings", Json::array({{{"message", "floor <not> found"}, {"samples", 1}, {"first_sample", "s0001"}}})}}},
        {"knn", {{"metric", "squared_chord"}, {"objects", 2}}},
        {"rec", rec},
        {"map", {{"s1", {{"objects", 1}}}}}}}};
  test::write_file(dir + "/results.json", results.dump(2));
  Json profile = Json::array();
  profile.push_back({{"node", "test"},
                     {"type", "io.simulator"},
                     {"calls", 4},
                     {"cache_hits", 0},
                     {"total_ms", 40.0},
                     {"mean_ms", 10.0},
                     {"p95_ms", 12.0},
                     {"source", true}});
  for (const char* n : {"segment", "knn", "vote", "rec", "map"})
    profile.push_back({{"node", n},
                       {"type", "x"},
                       {"calls", 4},
                       {"cache_hits", 0},
                       {"total_ms", 8.0},
                       {"mean_ms", 2.0},
                       {"p95_ms", 3.0}});
  profile[2]["state"] = "fitted";
  profile[2]["type"] = "classifiers.knn";
  test::write_file(dir + "/profile.json", profile.dump(2));
  test::write_file(dir + "/errors.json", Json::array({{{"sample", "s0002"},
                                                       {"index", 2},
                                                       {"node", "knn"},
                                                       {"phase", "run"},
                                                       {"category", "data"},
                                                       {"message", "bad <frame> & worse"}}})
                                             .dump(2));
  test::write_file(dir + "/plugins.json",
                   Json::array({{{"name", "io"}, {"version", "1.0.0"}, {"loaded", true}}}).dump());
  test::write_file(dir + "/artifacts/map/semantic_map.svg",
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"40\" height=\"20\"><rect width=\"40\" "
                   "height=\"20\" fill=\"#0a0\"/>"
                   "<image href=\"snapshots/object_0.png\" width=\"8\" height=\"8\"/>"
                   "<image href=\"http://example.com/x.png\" width=\"8\" height=\"8\"/></svg>");
  test::write_file(dir + "/artifacts/map/snapshots/object_0.png", kPng);
  test::write_file(
      dir + "/artifacts/map/semantic_map.json",
      Json{{"sequence", "s1"},
           {"objects",
            {{{"id", 0}, {"label", kEvilName}, {"confidence", 0.5}, {"position", {1.0, 2.0, 0.5}}, {"views", 3}}}}}
          .dump());
  test::write_file(dir + "/artifacts/pictures/s0000.png", kPng);
  test::write_file(dir + "/artifacts/segment/table.csv",
                   "method,class,\"note, quoted\"\ngeometric,floor,\"<i>x</i>\"\n");
}

}  // namespace

TEST_CASE("escape replaces every character that could start markup or end an attribute") {
  CHECK(report::escape("<a href=\"x\">'b' & c</a>") == "&lt;a href=&quot;x&quot;&gt;&#39;b&#39; &amp; c&lt;/a&gt;");
  CHECK(report::escape("plain text") == "plain text");
  CHECK(report::html_id("eval knn/<1>") == "eval-knn--1-");
}

TEST_CASE("base64 and data URIs") {
  CHECK(report::base64("") == "");
  CHECK(report::base64("f") == "Zg==");
  CHECK(report::base64("fo") == "Zm8=");
  CHECK(report::base64("foo") == "Zm9v");
  CHECK(report::base64("foobar") == "Zm9vYmFy");
  CHECK(report::base64(std::string("\xff\x00\x10", 3)) == "/wAQ");
  CHECK(report::data_uri("image/png", "foo") == "data:image/png;base64,Zm9v");
  CHECK(report::image_mime("a/b.PNG") == "image/png");
  CHECK(report::image_mime("map.svg") == "image/svg+xml");
  CHECK(report::image_mime("table.csv") == "");
}

TEST_CASE("numbers: integers as integers, 4 significant digits, null as a dash") {
  CHECK(report::format_value(Json(3)) == "3");
  CHECK(report::format_value(Json(0.123456)) == "0.1235");
  CHECK(report::format_value(Json(2.0)) == "2");
  CHECK(report::format_value(Json(nullptr)) == "&mdash;");
  CHECK(report::format_value(Json("<x>")) == "&lt;x&gt;");
  CHECK(report::format_value(Json(true)) == "true");
}

TEST_CASE("CSV: quoted fields keep commas, quotes and newlines") {
  const auto rows = report::parse_csv("a,b,c\n1,\"x, y\",\"say \"\"hi\"\"\"\r\n2,\"two\nlines\",\n");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] == std::vector<std::string>{"a", "b", "c"});
  CHECK(rows[1] == std::vector<std::string>{"1", "x, y", "say \"hi\""});
  CHECK(rows[2] == std::vector<std::string>{"2", "two\nlines", ""});
}

TEST_CASE("plots: a PR curve with AP in the legend, a heat map with names on both axes, a bar chart") {
  report::PrSeries s{"knn <1>", {{0.9, 1.0, 0.2}, {0.5, 0.8, 0.6}}, true, 0.72};
  report::PrSeries none{"nn", {{1.0, 0.5, 0.5}}, false, 0};
  const std::string pr = report::pr_curve_svg({s, none}, "pr");
  CHECK(has(pr, "<svg class=\"plot\" id=\"pr\""));
  CHECK(has(pr, "knn &lt;1&gt;  (AP 0.72)"));
  CHECK(has(pr, "nn  (AP n/a)"));
  CHECK(count(pr, "<polyline") == 1);  // a one-point series is a marker only
  CHECK(count(pr, "<circle") == 3);
  CHECK(has(pr, ">recall</text>"));
  CHECK(has(pr, ">precision</text>"));
  CHECK_FALSE(has(pr, "<1>"));

  report::Heatmap h;
  h.rows = {"cup", "<mug>"};
  h.columns = {"cup", "<mug>", "unknown"};
  h.counts = {{4, 0, 1}, {2, 2, 0}};
  const std::string hm = report::heatmap_svg(h, "cm");
  CHECK(count(hm, "<rect class=\"cell\"") == 6);
  CHECK(count(hm, "class=\"row-label\">&lt;mug&gt;</text>") == 1);
  CHECK(count(hm, "class=\"col-label\"") == 3);
  CHECK(has(hm, "linearGradient id=\"cm-scale\""));  // the colour scale
  CHECK(has(hm, ">100 %</text>"));
  CHECK(has(hm, "cup → cup: 4 (80 % of the row)"));
  CHECK_FALSE(has(hm, "<mug>"));

  const std::string bars = report::bar_chart_svg({{"segment", 12.5, "3 calls"}, {"knn", 0, ""}}, "ms", "t", "timings");
  CHECK(count(bars, "<rect class=\"bar\"") == 2);
  CHECK(has(bars, "12.5 ms  3 calls"));
}

TEST_CASE("the pipeline graph is read from config.resolved.yaml and drawn with names, types and port names") {
  const auto g = report::read_pipeline_graph(R"(pipeline: p
sources:
  train: {type: io.a}
  test: {type: io.b}
nodes:
  seg: {type: segmentation.geometric, inputs: {frame: source.frame}}
  feat: {type: features.sprh, inputs: {frame: source.frame, segments: seg.segments}}
  fuse: {type: fusion.mean, inputs: {scores: [feat.histograms, seg.segments]}}
settings: {run_source: test, fit_source: train}
)",
                                             "p.yaml");
  REQUIRE(g.nodes.size() == 4);
  CHECK(g.nodes[0].name == "source");
  CHECK(g.nodes[0].detail == "train: io.a (fit), test: io.b (run)");
  CHECK(g.nodes[2].type == "features.sprh");
  REQUIRE(g.edges.size() == 5);
  CHECK(g.edges[2].from == 1);
  CHECK(g.edges[2].to == 2);
  CHECK(g.edges[2].from_port == "segments");
  CHECK(g.edges[2].to_port == "segments");
  const std::string svg = report::graph_svg(g, "graph");
  CHECK(count(svg, "<g class=\"node\">") == 4);
  CHECK(count(svg, "<path class=\"edge\"") == 5);
  CHECK(has(svg, ">fusion.mean</text>"));
  CHECK(has(svg, "class=\"port\" fill=\"#1f4e79\">scores</text>"));
  CHECK(has(svg, "<title>seg.segments → feat.segments</title>"));
  // deeper nodes are drawn lower: source < seg < feat < fuse
  auto y_of = [&](const std::string& name) {
    const auto p = svg.find(">" + name + "</text>");
    const auto y = svg.rfind(" y=\"", p);
    return std::stod(svg.substr(y + 4));
  };
  CHECK(y_of("source") < y_of("seg"));
  CHECK(y_of("seg") < y_of("feat"));
  CHECK(y_of("feat") < y_of("fuse"));

  try {
    report::read_pipeline_graph("nodes: [unclosed", "bad.yaml");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(has(e.describe(), "bad.yaml"));
  }
}

TEST_CASE("a run directory's report has a section for each thing the run holds, all text escaped") {
  test::TempDir tmp;
  write_fixture_run(tmp / "run");
  std::vector<std::string> warnings;
  const std::string html = report::run_report(tmp / "run", warnings);
  CHECK(warnings.empty());
  for (const char* id :
       {"overview", "pipeline", "recognition", "semantic-map", "pictures", "tables", "measures", "timings", "failures"})
    CHECK_MESSAGE(has(html, std::string("<section id=\"") + id + "\">"), id);
  CHECK_FALSE(has(html, "<section id=\"segmentation\">"));  // no eval.segmentation node
  for (const char* plot : {"id=\"pipeline-graph\"", "id=\"pr-curves\"", "id=\"confusion-rec\"", "id=\"timings\""})
    CHECK_MESSAGE(has(html, plot), plot);
  // injection: object names, messages, CSV cells and the pipeline doc are text, never markup
  CHECK_FALSE(has(html, "<script"));
  CHECK_FALSE(has(html, "<b>run</b>"));
  CHECK_FALSE(has(html, "<i>x</i>"));
  CHECK(has(html, "&lt;script&gt;alert(1)&lt;/script&gt; &amp; &quot;chair&quot;"));
  CHECK(has(html, "bad &lt;frame&gt; &amp; worse"));
  CHECK(has(html, "floor &lt;not&gt; found"));
  // self-contained: pictures are data: URIs, nothing is fetched
  CHECK(has(html, "<img src=\"data:image/svg+xml;base64,"));
  CHECK(has(html, "<img src=\"data:image/png;base64," + report::base64(kPng) + "\""));
  CHECK_FALSE(has(html, "src=\"http"));
  CHECK_FALSE(has(html, "href=\"http"));
  CHECK(has(html, "Content-Security-Policy"));
  // the map's snapshot is inside the map picture, the web reference is dropped
  const std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"40\" height=\"20\"><rect width=\"40\" height=\"20\" "
      "fill=\"#0a0\"/>"
      "<image href=\"" +
      report::data_uri("image/png", kPng) +
      "\" width=\"8\" height=\"8\"/>"
      "<image href=\"\" width=\"8\" height=\"8\"/></svg>";
  CHECK(has(html, report::data_uri("image/svg+xml", svg)));
  CHECK_FALSE(has(html, "artifacts/map/snapshots/object_0.png"));  // not also listed as a picture
  // the trained node (profile.json has its state) has a double border
  CHECK(has(html, "<title>knn (classifiers.knn)</title><rect"));
  CHECK(count(html, "rx=\"4\" fill=\"none\"") == 1);
}

TEST_CASE("optional files that are malformed become warnings on the page; results.json must be good") {
  test::TempDir tmp;
  write_fixture_run(tmp / "run");
  test::write_file(tmp / "run/profile.json", "[{\"node\": ");
  std::vector<std::string> warnings;
  const std::string html = report::run_report(tmp / "run", warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(has(warnings[0], tmp / "run/profile.json"));
  CHECK(has(html, "<div class=\"notice\">"));
  CHECK_FALSE(has(html, "<section id=\"timings\">"));

  test::write_file(tmp / "run/config.resolved.yaml", "nodes: {a: [");
  warnings.clear();
  const std::string no_graph = report::run_report(tmp / "run", warnings);
  REQUIRE(warnings.size() == 2);
  CHECK(has(warnings[1], tmp / "run/config.resolved.yaml"));
  CHECK_FALSE(has(no_graph, "<section id=\"pipeline\">"));
  CHECK(has(no_graph, "<section id=\"recognition\">"));  // known from results.json's shape

  test::write_file(tmp / "run/results.json", "{\"nodes\": {\"a\": 1,,}}");
  try {
    report::run_report(tmp / "run", warnings);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(has(e.describe(), tmp / "run/results.json"));
    CHECK(has(e.describe(), "malformed JSON"));
  }
}

TEST_CASE("homesight report: default and --out paths, errors named with the file and the documented exit codes") {
  test::TempDir tmp;
  write_fixture_run(tmp / "run");
  auto r = test::run_cli({"report", tmp / "run"});
  CHECK(r.exit_code == 0);
  CHECK(fs::is_regular_file(tmp / "run/report.html"));
  CHECK(r.out == tmp / "run/report.html\n");
  r = test::run_cli({"report", tmp / "run", "--out", tmp / "elsewhere/r.html"});
  CHECK(r.exit_code == 0);
  CHECK(fs::is_regular_file(tmp / "elsewhere/r.html"));

  r = test::run_cli({"report", "--help"});
  CHECK(r.exit_code == 0);
  CHECK(has(r.out, "--out FILE"));
  r = test::run_cli({"--help"});
  CHECK(has(r.out, "report DIR"));

  r = test::run_cli({"report"});
  CHECK(r.exit_code == 2);
  r = test::run_cli({"report", tmp / "missing"});
  CHECK(r.exit_code == 2);
  CHECK(has(r.err, tmp / "missing"));
  CHECK(has(r.err, "does not exist"));
  fs::create_directories(tmp / "empty");
  r = test::run_cli({"report", tmp / "empty"});
  CHECK(r.exit_code == 2);
  CHECK(has(r.err, "neither a run directory"));
  test::write_file(tmp / "run/results.json", "{\"nodes\": ");
  r = test::run_cli({"report", tmp / "run"});
  CHECK(r.exit_code == 1);
  CHECK(has(r.err, tmp / "run/results.json: error: malformed JSON"));
}

TEST_CASE("a real run of any pipeline: the graph, the measures and timings, and failed samples from errors.json") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", R"(pipeline: tiny
sources:
  test: {type: test.counter, params: {count: 4}}
nodes:
  feat: {type: test.scale, inputs: {x: source.value}, params: {factor: 2}}
  fail: {type: test.fail_on, inputs: {x: feat.y}, params: {sample: s0002}}
  out: {type: test.collect, inputs: {x: fail.y}}
)");
  auto r = test::run_cli(
      {"--plugin-path", test::test_plugin_dir(), "run", tmp / "p.yaml", "--out", tmp / "run", "--no-cache"});
  REQUIRE(r.exit_code == 3);  // one sample failed
  r = test::run_cli({"report", tmp / "run"});
  REQUIRE(r.exit_code == 0);
  const std::string html = test::read_file(tmp / "run/report.html");
  CHECK(has(html, "<title>homesight run: tiny</title>"));
  CHECK(has(html, ">test.scale</text>"));
  CHECK(has(html, "<title>feat.y → fail.x</title>"));
  CHECK(has(html, "<section id=\"timings\">"));
  CHECK(has(html, "test.fail_on fails on purpose"));
  CHECK(has(html, "<section id=\"measures\">"));
  CHECK_FALSE(has(html, "<section id=\"recognition\">"));
  CHECK_FALSE(has(html, "<section id=\"semantic-map\">"));
  CHECK_FALSE(has(html, "<section id=\"pictures\">"));
}

TEST_CASE("a sweep directory: what was swept, the table, charts of the varying measures, per-point reports") {
  test::TempDir tmp;
  test::write_file(tmp / "p.yaml", R"(pipeline: sw
sources:
  test: {type: test.counter, params: {count: 3}}
nodes:
  feat: {type: test.scale, inputs: {x: source.value}}
  out: {type: test.collect, inputs: {x: feat.y}}
)");
  auto r = test::run_cli({"--plugin-path", test::test_plugin_dir(), "sweep", tmp / "p.yaml", "--grid",
                          "feat.factor=1,2,3", "--out", tmp / "sweep", "--no-cache"});
  REQUIRE(r.exit_code == 0);
  r = test::run_cli({"report", tmp / "sweep", "--points"});
  REQUIRE(r.exit_code == 0);
  const std::string html = test::read_file(tmp / "sweep/report.html");
  CHECK(has(html, "<title>homesight sweep: sw</title>"));
  CHECK(has(html, "<code>feat.factor</code> = 1, 2, 3"));
  CHECK(has(html, "3 of 3 finished, 3 ok"));
  CHECK(has(html, "<section id=\"table\">"));
  CHECK(has(html, "id=\"measure-out-sum\""));  // out.sum = 3, 6, 9 varies; out.count does not
  CHECK_FALSE(has(html, "id=\"measure-out-count\""));
  CHECK(has(html, "id=\"point-seconds\""));
  std::size_t linked = 0;
  for (const auto& e : fs::directory_iterator(tmp / "sweep/points")) {
    const std::string id = e.path().filename().string();
    CHECK(fs::is_regular_file(e.path() / "report.html"));
    linked += has(html, "href=\"points/" + id + "/report.html\"");
  }
  CHECK(linked == 3);
  // --out elsewhere: the links still reach the points
  r = test::run_cli({"report", tmp / "sweep", "--out", tmp / "out/sweep.html"});
  REQUIRE(r.exit_code == 0);
  CHECK(has(test::read_file(tmp / "out/sweep.html"), "href=\"../sweep/points/"));
}
