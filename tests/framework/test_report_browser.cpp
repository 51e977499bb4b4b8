// `homesight report` in a real browser: Debian's headless Chromium opens a report of a fixture
// run directory (recognition measures, segmentation measures, semantic map, pictures, failed
// samples), takes a screenshot, and the test checks that
//   - the screenshot is written, 1280×2000 and not a blank page;
//   - the page logged nothing to the console (Chromium with --enable-logging=stderr prints every
//     console message and uncaught exception as `INFO:CONSOLE(...)` lines; with the report's
//     Content-Security-Policy, any attempt to load something from outside is one too) — the
//     checking page below logs and throws on purpose, proving the check can see them;
//   - the plots are in the rendered DOM and were laid out with a size, and every picture decoded
//     (a copy of the page with a small checking script added reports what the browser measured).
// Skipped (passes, with a message) when /usr/bin/chromium is not installed.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <sstream>

#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

const char* kChromium = "/usr/bin/chromium";

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct Browser {
  int exit_code = -1;
  std::string dom, log;
};

// One headless Chromium run over FILE: --dump-dom to stdout, the log to stderr, optionally a
// screenshot. Its own profile directory, so it neither reads nor writes ~/.config/chromium.
Browser chromium(const test::TempDir& tmp, const std::string& file, const std::string& screenshot = "") {
  static int n = 0;
  const std::string tag = std::to_string(n++);
  std::string cmd = std::string("timeout 60 ") + kChromium +
                    " --headless --no-sandbox --disable-gpu --disable-background-networking"
                    " --no-first-run --disable-extensions --user-data-dir=" +
                    quote(tmp / ("profile" + tag)) + " --enable-logging=stderr --v=0 --window-size=1280,2000";
  if (!screenshot.empty()) cmd += " --screenshot=" + quote(screenshot);
  cmd +=
      " --dump-dom " + quote("file://" + file) + " >" + quote(tmp / ("dom" + tag)) + " 2>" + quote(tmp / ("log" + tag));
  const int status = std::system(cmd.c_str());
  Browser b;
  b.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  b.dom = test::read_file(tmp / ("dom" + tag));
  b.log = test::read_file(tmp / ("log" + tag));
  return b;
}

// The console messages in a Chromium log: lines with ":CONSOLE" (console.* calls, uncaught
// exceptions, CSP violations) or "Uncaught".
std::vector<std::string> console_lines(const std::string& log) {
  std::vector<std::string> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (has(line, ":CONSOLE") || has(line, "Uncaught")) out.push_back(line);
  return out;
}

// A PNG's width and height (IHDR), or 0×0 when the bytes are not a PNG.
std::pair<unsigned, unsigned> png_size(const std::string& png) {
  if (png.size() < 24 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || png.compare(12, 4, "IHDR") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    return unsigned((unsigned char)png[at]) << 24 | unsigned((unsigned char)png[at + 1]) << 16 |
           unsigned((unsigned char)png[at + 2]) << 8 | unsigned((unsigned char)png[at + 3]);
  };
  return {be32(16), be32(20)};
}

const std::string kPng(
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x08\x00\x00\x00\x08\x08\x02\x00\x00"
    "\x00\x4b\x6d\x29\xdc\x00\x00\x00\x11\x49\x44\x41\x54\x78\xda\x63\x38\xa1\xa1\x81\x15\x31\x0c\x2d\x09\x00\x82\x5d"
    "\x46\x01\x17\x62\x89\x75\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
    74);

void write_fixture_run(const std::string& dir) {
  test::write_file(dir + "/config.resolved.yaml", R"(pipeline: browser_fixture
doc: A fixture run for the browser test
sources:
  test: {type: io.simulator}
nodes:
  segment: {type: segmentation.geometric, inputs: {frame: source.frame}}
  sprh: {type: features.sprh, inputs: {frame: source.frame, segments: segment.segments}}
  knn: {type: classifiers.knn, inputs: {histograms: sprh.histograms}}
  rec: {type: eval.recognition, inputs: {frame: source.frame, segments: segment.segments, scores: knn.scores}}
  seg_eval: {type: eval.segmentation, inputs: {frame: source.frame, labels: segment.labels}}
  map: {type: map.semantic, inputs: {frame: source.frame, scores: knn.scores}}
settings: {run_source: test, fit_source: test}
)");
  const std::vector<std::string> objects = {"red <sofa>", "black office chair", "cup & saucer", "floor lamp"};
  Json counts = Json::array();
  for (std::size_t r = 0; r < objects.size(); ++r) {
    Json row = Json::array();
    for (std::size_t c = 0; c < objects.size() + 2; ++c) row.push_back(r == c ? 9 - int(r) : int((r + c) % 3));
    counts.push_back(row);
  }
  Json columns = objects;
  columns.push_back("tie");
  columns.push_back("unknown");
  Json curve = Json::array();
  for (int k = 0; k < 8; ++k)
    curve.push_back({{"threshold", 1.0 - k / 8.0}, {"precision", 1.0 - k * 0.05}, {"recall", (k + 1) / 9.0}});
  Json rec = {{"candidates", 60}, {"views", 48},
              {"recall", 0.79},   {"micro", {{"precision", 0.7}, {"recall", 0.79}}},
              {"pr_area", 0.74},  {"confusion", {{"rows", objects}, {"columns", columns}, {"counts", counts}}},
              {"pr_curve", curve}};
  Json seg = {{"method", "geometric"},
              {"precision", {{"floor", 0.97}, {"wall", 0.99}, {"object", 0.9}}},
              {"recall", {{"floor", 0.94}, {"wall", 0.55}, {"object", 0.35}}},
              {"ms_per_frame", {{"mean", 25.0}, {"p95", 80.0}}},
              {"confusion", {{"floor", {{"floor", 900}, {"wall", 10}}}, {"wall", {{"floor", 20}, {"wall", 600}}}}}};
  Json results = {
      {"pipeline", "browser_fixture"},
      {"samples", 6},
      {"failed", 1},
      {"interrupted", false},
      {"nodes", {{"segment", {{"frames", 6}}}, {"rec", rec}, {"seg_eval", seg}, {"map", {{"s1", {{"objects", 2}}}}}}}};
  test::write_file(dir + "/results.json", results.dump(2));
  Json profile = Json::array();
  double ms = 5;
  for (const char* n : {"segment", "sprh", "knn", "rec", "seg_eval", "map"}) {
    profile.push_back(
        {{"node", n}, {"calls", 6}, {"cache_hits", 0}, {"total_ms", ms * 6}, {"mean_ms", ms}, {"p95_ms", ms * 1.5}});
    ms *= 1.7;
  }
  test::write_file(dir + "/profile.json", profile.dump(2));
  test::write_file(dir + "/errors.json", Json::array({{{"sample", "f0003"},
                                                       {"index", 3},
                                                       {"node", "sprh"},
                                                       {"phase", "run"},
                                                       {"category", "data"},
                                                       {"message", "segment 2 has no points"}}})
                                             .dump(2));
  test::write_file(
      dir + "/artifacts/map/semantic_map.svg",
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" height=\"200\"><rect width=\"400\" height=\"200\" "
      "fill=\"#eee\"/><circle cx=\"100\" cy=\"100\" r=\"20\" fill=\"#2a2\"/><image x=\"130\" y=\"80\" width=\"40\" "
      "height=\"40\" href=\"snapshots/object_0.png\"/></svg>");
  test::write_file(dir + "/artifacts/map/snapshots/object_0.png", kPng);
  test::write_file(dir + "/artifacts/pictures/s0000.png", kPng);
}

}  // namespace

TEST_CASE("the report renders in headless Chromium: screenshot, no console message, plots laid out, pictures decoded") {
  if (access(kChromium, X_OK) != 0) {
    MESSAGE("skipped: /usr/bin/chromium is not installed (scripts/setup.sh installs Debian's chromium)");
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  test::TempDir tmp("homesight-browser");
  write_fixture_run(tmp / "run");
  const auto r = test::run_cli({"report", tmp / "run"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const std::string report = tmp / "run/report.html";

  // 1. the page as written: a screenshot, the DOM after load, the console
  const std::string shot = tmp / "report.png";
  const Browser page = chromium(tmp, report, shot);
  REQUIRE_MESSAGE(page.exit_code == 0, page.log);
  const auto console = console_lines(page.log);
  for (const auto& line : console) MESSAGE(line);
  CHECK(console.empty());
  for (const char* id : {"pipeline-graph", "pr-curves", "confusion-rec", "seg-confusion-seg_eval", "timings"})
    CHECK_MESSAGE(has(page.dom, std::string("<svg class=\"plot\" id=\"") + id + "\""), id);
  const std::string png = test::read_file(shot);
  CHECK(png_size(png) == std::pair<unsigned, unsigned>{1280, 2000});
  // A blank 1280×2000 page is about 10 KB as Chromium encodes it; this one has graphs and pictures.
  CHECK(png.size() > 40000);

  // 2. what the browser laid out: a copy of the page with a checking script (the report itself
  //    has no script, and its Content-Security-Policy would block one). The script then logs and
  //    throws, which shows that the console check above sees such messages.
  std::string html = test::read_file(report);
  const auto csp = html.find("<meta http-equiv=\"Content-Security-Policy\"");
  REQUIRE(csp != std::string::npos);
  html.erase(csp, html.find('>', csp) + 1 - csp);
  const auto body = html.rfind("</body>");
  REQUIRE(body != std::string::npos);
  html.insert(body, R"(<pre id="render-check"></pre><script>
window.addEventListener('load', function () {
  var out = [];
  document.querySelectorAll('svg.plot').forEach(function (s) {
    var r = s.getBoundingClientRect();
    out.push('plot ' + s.id + ' ' + Math.round(r.width) + ' ' + Math.round(r.height) + ' ' + s.querySelectorAll('*').length);
  });
  document.querySelectorAll('img').forEach(function (i) {
    out.push('img ' + (i.complete ? 'complete' : 'loading') + ' ' + i.naturalWidth + ' ' + i.naturalHeight);
  });
  document.getElementById('render-check').textContent = out.join('\n');
  console.error('render-check-done');
  undefined_function();
});
</script>)");
  test::write_file(tmp / "check.html", html);
  const Browser check = chromium(tmp, tmp / "check.html");
  const auto from = check.dom.find("<pre id=\"render-check\">"), to = check.dom.find("</pre>", from);
  REQUIRE(from != std::string::npos);
  std::istringstream lines(check.dom.substr(from + 23, to - from - 23));
  std::size_t plots = 0, images = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream f(line);
    std::string kind, a;
    f >> kind >> a;
    if (kind == "plot") {
      double w = 0, h = 0, elements = 0;
      f >> w >> h >> elements;
      CHECK_MESSAGE(w > 50, line);
      CHECK_MESSAGE(h > 50, line);
      CHECK_MESSAGE(elements > 5, line);
      ++plots;
    } else if (kind == "img") {
      double w = 0, h = 0;
      f >> w >> h;
      CHECK_MESSAGE(a == "complete", line);
      CHECK_MESSAGE(w > 0, line);  // a picture that did not decode has naturalWidth 0
      ++images;
    }
  }
  const auto check_console = console_lines(check.log);
  CHECK(check_console.size() >= 2);
  CHECK(has(check.log, "render-check-done"));
  CHECK(has(check.log, "Uncaught ReferenceError"));
  CHECK(plots == 5);   // the pipeline graph, the PR curves, two confusion heat maps, the timings
  CHECK(images == 2);  // the semantic map and the scene picture
  MESSAGE("browser test took " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s");
}
