// scripts/reproduce_tables.py (docs/reproduce.md) on the fixture tests/fixtures/reproduce/: the
// three sweeps' table.csv with made-up numbers and a made-up stand-in for ../shared/thesis
// (make_fixture.py writes both). Each table shows the thesis' value beside ours for the same
// configuration and `check` passes; a thesis row taken away is an error of `check`, naming the
// row; without the thesis' directory `tables`, `check` and reproduce.sh stop naming its path.
// No sweep runs here: seconds, where test_reproduce_small runs the real thing.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_support.h"

using namespace homesight::test;
namespace fs = std::filesystem;

namespace {

int sh(const std::string& cmd) {
  int rc = std::system(cmd.c_str());
  if (rc == -1) return -1;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

bool has_python() { return std::system("python3 --version > /dev/null 2>&1") == 0; }

std::string script() { return source_dir() + "/scripts/reproduce_tables.py"; }

// OUT/sweeps from the fixture, and a copy of the fixture's thesis directory the test may change.
struct Fixture {
  TempDir tmp{"homesight-reproduce-tables"};
  std::string out = tmp / "out";
  std::string thesis = tmp / "thesis";
  Fixture() {
    const std::string fx = source_dir() + "/tests/fixtures/reproduce";
    fs::create_directories(out);
    fs::copy(fx + "/sweeps", out + "/sweeps", fs::copy_options::recursive);
    fs::copy(fx + "/thesis", thesis, fs::copy_options::recursive);
  }
  // Runs `reproduce_tables.py CMD OUT --thesis DIR`; its stdout and stderr in *output.
  int run(const std::string& cmd, std::string* output, const std::string& dir = "") {
    const std::string log = tmp / (cmd + ".log");
    int rc = sh("python3 '" + script() + "' " + cmd + " '" + out + "' --thesis '" + (dir.empty() ? thesis : dir) +
                "' > '" + log + "' 2>&1");
    *output = read_file(log);
    return rc;
  }
};

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The line of a CSV file that starts with prefix, or "".
std::string line_starting(const std::string& path, const std::string& prefix) {
  for (const auto& l : lines_of(path))
    if (l.rfind(prefix, 0) == 0) return l;
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Drops the lines of a file that start with prefix.
void drop_lines(const std::string& path, const std::string& prefix) {
  std::string kept;
  for (const auto& l : lines_of(path))
    if (l.rfind(prefix, 0) != 0) kept += l + "\n";
  write_file(path, kept);
}

}  // namespace

TEST_CASE("reproduce_tables.py puts the thesis' value beside ours in every table") {
  if (!has_python()) {
    MESSAGE("python3 not found: skipped");
    return;
  }
  Fixture f;
  std::string log;
  REQUIRE(f.run("tables", &log) == 0);
  INFO(log);

  // Table A.1, L2, SPRH 3x3, OppCo 8x8, TRGB 8: ours 0.4321 (fixture), the thesis' 82.89 as printed.
  const std::string a1 = f.out + "/table_A_1.csv";
  CHECK(lines_of(a1).at(0) ==
        "distance,sprh,oppco,trgb,ours_recall,thesis_recall,delta_recall,ours_strict_recall,ours_avg_labels,"
        "thesis_avg_labels,ours_ties,ours_ties_pct,thesis_ties,thesis_ties_pct,status,notes");
  CHECK(lines_of(a1).size() == 19);
  CHECK(line_starting(a1, "L2,3x3,8x8,8,").rfind("L2,3x3,8x8,8,43.2100,82.89,-39.6800,", 0) == 0);
  const std::string a1md = read_file(f.out + "/table_A_1.md");
  CHECK(contains(a1md, "| ours recall | thesis recall | Δ recall | ours strict |"));
  CHECK(contains(a1md, "| L2 | 3x3 | 8x8 | 8 | 43.2 | 82.89 | −39.7 |"));
  // The captions give both scales (fixture: 55 offline views of 6 objects; the thesis' 21,411).
  CHECK(contains(a1md, "Scale (offline): ours 55 test views of 6 objects, the thesis 21,411 examples of 52 objects"));

  // An unreadable thesis cell (NOTES.md): "—" and a footnote; the row paired by its place in the grid.
  const std::string a2md = read_file(f.out + "/table_A_2.md");
  CHECK(contains(a2md, "| chi2 | 4x4 | 8x8 | 32 (thesis: —) [1] |"));
  CHECK(contains(a2md, "[1] The thesis' trgb cell of this row is unreadable"));
  CHECK(line_starting(f.out + "/table_A_2.csv", "chi2,4x4,8x8,32,").find(",paired,") != std::string::npos);
  // Table 6.2 disagreeing with Table A.3: a footnote quoting both.
  CHECK(contains(read_file(f.out + "/table_6_2.md"), "The thesis disagrees with itself: Table A.3 prints avg_labels"));

  // Table 4.2: the thesis' row beside our in-range measure; the strict measure and our two
  // baselines are ours only, the thesis' MRF rows listed as not run.
  const std::string t42 = f.out + "/table_4_2.csv";
  CHECK(lines_of(t42).size() == 8);
  CHECK(line_starting(t42, "Geometric,").find(",paired,") != std::string::npos);
  CHECK(line_starting(t42, "Geometric\\, strict,").empty());  // quoted: the name holds a comma
  CHECK(line_starting(t42, "\"Geometric, strict\",").find(",ours_only,") != std::string::npos);
  CHECK(line_starting(t42, "pcl_stock,").find(",ours_only,") != std::string::npos);
  CHECK(line_starting(t42, "[17] strong regul.,").find(",not_run,") != std::string::npos);
  // Table 5.1, one row per combination, the thesis' whole percentages beside ours.
  CHECK(lines_of(f.out + "/table_5_1.csv").size() == 16);
  CHECK(lines_of(f.out + "/table_6_1.csv").size() == 33);
  CHECK(lines_of(f.out + "/table_6_3.csv").size() == 13);

  const std::string summary = read_file(f.out + "/summary.md");
  CHECK(contains(summary, "within 5 points of the thesis or above"));
  CHECK(contains(summary, "| Table A.1 | 18 |"));
  CHECK_FALSE(contains(summary, "thesis value: see Table"));

  std::string out;
  CHECK(f.run("check", &out) == 0);
  INFO(out);
  CHECK(contains(out, "ok: 17 tables"));
  CHECK(contains(out, "note: Table 4.2: thesis row [17] strong regul."));
}

TEST_CASE("a row of ours without its thesis row is an error of check") {
  if (!has_python()) {
    MESSAGE("python3 not found: skipped");
    return;
  }
  Fixture f;
  std::string log;
  drop_lines(f.thesis + "/table_A_1.csv", "L2,3x3,8x8,16,");
  REQUIRE(f.run("tables", &log) == 0);  // the tables are still written, to be looked at
  INFO(log);
  CHECK(contains(log, "Table A.1: our row L2/3x3/8x8/16 has no thesis row"));
  CHECK(line_starting(f.out + "/table_A_1.csv", "L2,3x3,8x8,16,").find(",no_thesis,") != std::string::npos);
  CHECK(contains(read_file(f.out + "/table_A_1.md"), "| no thesis row |"));

  std::string out;
  CHECK(f.run("check", &out) == 1);
  INFO(out);
  CHECK(contains(out, "error: Table A.1: our row L2/3x3/8x8/16 has no thesis row in " + f.thesis + "/table_A_1.csv"));
  CHECK(contains(out, "check: 1 error(s)"));

  // A thesis row of ours that we do not produce is listed, not an error: the file is then stale
  // until `tables` runs again.
  Fixture g;
  std::ofstream(g.thesis + "/table_5_1.csv", std::ios::app) << "sift+sift,1,0,0,0,50,40,30\n";
  REQUIRE(g.run("tables", &log) == 0);
  CHECK(g.run("check", &out) == 0);
  CHECK(contains(out, "note: Table 5.1: thesis row sift+sift"));
  CHECK(contains(out, "not run at this scale"));
  std::ofstream(g.thesis + "/table_5_1.csv", std::ios::app) << "hue+hue,0,0,1,0,50,40,30\n";
  CHECK(g.run("check", &out) == 1);
  CHECK(contains(out, "table_5_1.csv: not what the sweeps and"));
}

TEST_CASE("without the thesis' tables, tables, check and reproduce.sh stop naming the path") {
  if (!has_python()) {
    MESSAGE("python3 not found: skipped");
    return;
  }
  Fixture f;
  const std::string none = f.tmp / "no-thesis";
  std::string out;
  CHECK(f.run("tables", &out, none) == 1);
  CHECK(contains(out, "the thesis' tables are not at " + none));
  CHECK_FALSE(fs::exists(f.out + "/summary.md"));
  CHECK(f.run("check", &out, none) == 1);
  CHECK(contains(out, "the thesis' tables are not at " + none));

  // reproduce.sh says so before running any sweep.
  const std::string log = f.tmp / "reproduce.log";
  int rc = sh("'" + source_dir() + "/scripts/reproduce.sh' --scale tiny --out '" + (f.tmp / "r") + "' --bin '" +
              binary_dir() + "/bin/homesight' --thesis '" + none + "' > '" + log + "' 2>&1");
  out = read_file(log);
  INFO(out);
  CHECK(rc == 2);
  CHECK(contains(out, "the thesis' tables are not at " + none));
  CHECK_FALSE(fs::exists(f.tmp / "r/sweeps/segmentation"));
}
