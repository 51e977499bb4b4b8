// scripts/reproduce.sh (docs/reproduce.md) end to end at its `tiny` scale: the three
// thesis sweeps (segmentation, nearest neighbour, network) and the demo's classifier on the
// nearest neighbour's online room run for real with `homesight sweep`,
// and every thesis table (table_4_2, table_5_1, table_6_1..6_3, table_A_1..A_12, .csv and .md)
// and summary.md exist with our rows beside the thesis' (read from ../shared/thesis) and
// reproduce_tables.py check passes; a re-run resumes (every sweep point is skipped). Without
// ../shared/thesis the tables cannot be made: the sweeps run alone (--no-tables), and say so.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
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

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

// The thesis' value of COLUMN in the row of THESIS/table_TID.csv whose first cells are KEY.
std::string thesis_cell(const std::string& thesis, const std::string& tid, const std::string& key,
                        const std::string& column) {
  auto lines = lines_of(thesis + "/table_" + tid + ".csv");
  if (lines.empty()) return "";
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  auto header = split(lines[0]);
  std::size_t col = 0;
  while (col < header.size() && header[col] != column) ++col;
  for (std::size_t i = 1; i < lines.size(); ++i)
    if (lines[i].rfind(key, 0) == 0) {
      auto cells = split(lines[i]);
      return col < cells.size() ? cells[col] : "";
    }
  return "";
}

TEST_CASE("scripts/reproduce.sh --scale tiny writes every thesis table") {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) {
    MESSAGE("python3 not found: skipped");
    return;
  }
  TempDir tmp("homesight-reproduce");
  const std::string out = tmp / "reproduce";
  const std::string script = source_dir() + "/scripts/reproduce.sh";
  const std::string bin = binary_dir() + "/bin/homesight";
  const std::string thesis = source_dir() + "/../shared/thesis";
  const bool have_thesis = fs::is_directory(thesis);
  const std::string log = tmp / "log.txt";
  const std::string cmd = "'" + script + "' --scale tiny --threads 2 --out '" + out + "' --bin '" + bin + "'" +
                          (have_thesis ? "" : " --no-tables") + " > '" + log + "' 2>&1";
  int rc = sh(cmd);
  INFO(read_file(log));
  REQUIRE(rc == 0);

  if (!have_thesis) {
    MESSAGE(thesis << " not found: the sweeps ran alone (--no-tables); the tables beside the thesis' are not checked");
    for (const char* name : {"segmentation", "knn", "network", "demo"})
      CHECK(fs::exists(out + "/sweeps/" + name + "/table.csv"));
    const std::string before = read_file(out + "/sweeps/knn/table.csv");
    rc = sh(cmd);
    INFO(read_file(log));
    REQUIRE(rc == 0);
    CHECK(read_file(log).find("finished before, skipped") != std::string::npos);
    CHECK(read_file(out + "/sweeps/knn/table.csv") == before);
    return;
  }

  // reproduce.sh ran the check; again here for its output: every row of ours beside its thesis
  // row, the files current, the values sane.
  const std::string check = tmp / "check.txt";
  rc = sh("python3 '" + source_dir() + "/scripts/reproduce_tables.py' check '" + out + "' --thesis '" + thesis +
          "' > '" + check + "' 2>&1");
  INFO(read_file(check));
  CHECK(rc == 0);
  CHECK(read_file(check).find("ok: 17 tables") != std::string::npos);
  CHECK(read_file(out + "/check.txt") == read_file(check));

  // The thesis' layouts, with the thesis' values (as printed in its CSV) beside ours.
  auto beside = [](const std::string& row, const std::string& value) {
    return !value.empty() && row.find("," + value + ",") != std::string::npos;
  };
  auto t51 = lines_of(out + "/table_5_1.csv");
  REQUIRE(t51.size() == 16);
  CHECK(t51[0].rfind("features,ours_offline,thesis_offline,delta_offline,ours_single_view_online,", 0) == 0);
  CHECK(t51[1].rfind("sift,", 0) == 0);
  CHECK(beside(t51[1], thesis_cell(thesis, "5_1", "sift,", "offline_pct")));
  CHECK(t51[15].rfind("sift+trgb+hue+sprh,", 0) == 0);
  auto t61 = lines_of(out + "/table_6_1.csv");
  REQUIRE(t61.size() == 33);
  CHECK(t61[0].rfind("feature,size,distance,ours_recall,thesis_recall,delta_recall,ours_strict_recall,", 0) == 0);
  CHECK(t61[1].rfind("sprh,3x3,L2,", 0) == 0);
  CHECK(beside(t61[1], thesis_cell(thesis, "6_1", "sprh,3x3,L2,", "recall_pct")));
  CHECK(lines_of(out + "/table_6_2.csv").size() == 13);
  CHECK(lines_of(out + "/table_6_3.csv").size() == 13);
  // Below Table 6.3: our classifier's row from the demo sweep, beside the thesis' best row (the
  // most correct objects: 13 of its 20).
  const std::string t63 = read_file(out + "/table_6_3.md");
  CHECK(t63.find("Beyond the thesis: our classifier on the same room") != std::string::npos);
  CHECK(t63.find("| **ours, `pipelines/demo.yaml`** |") != std::string::npos);
  CHECK(t63.find("| 13 of 20 | 65 % |") != std::string::npos);
  CHECK(read_file(out + "/summary.md").find("### Beyond the thesis") != std::string::npos);
  auto t42 = lines_of(out + "/table_4_2.csv");
  // Ours: geometric by the in-range measure (beside the thesis), by the strict one, and two
  // baselines; the thesis' three MRF rows, not run.
  REQUIRE(t42.size() == 8);
  CHECK(t42[1].rfind("Geometric,", 0) == 0);
  CHECK(t42[1].find(",paired,") != std::string::npos);
  CHECK(t42[2].rfind("\"Geometric, strict\",", 0) == 0);
  for (int i = 1; i <= 12; ++i) {
    const std::string tid = "A_" + std::to_string(i);
    auto rows = lines_of(out + "/table_" + tid + ".csv");
    CHECK(rows.size() == 19);
    CHECK(fs::exists(out + "/table_" + tid + ".md"));
    // The first configuration (distance, SPRH 3x3, OppCo 8x8, TRGB 8): the thesis' recall beside ours.
    REQUIRE(rows.size() > 1);
    const std::string key = rows[1].substr(0, rows[1].find(",3x3,8x8,8,") + 11);
    CHECK(key.size() > 11);
    CHECK(beside(rows[1], thesis_cell(thesis, tid, key, "recall_pct")));
  }
  const std::string a1 = read_file(out + "/table_A_1.md");
  CHECK(a1.find("| ours recall | thesis recall | Δ recall | ours strict |") != std::string::npos);
  CHECK(a1.find("the thesis 21,411 examples") != std::string::npos);
  const std::string summary = read_file(out + "/summary.md");
  CHECK(summary.find("Offline → online gap") != std::string::npos);
  CHECK(summary.find("within 5 points of the thesis or above") != std::string::npos);
  CHECK(summary.find("thesis value: see Table") == std::string::npos);

  // Resumable: a second run skips every finished point and writes the same tables.
  const std::string before = read_file(out + "/table_6_2.csv");
  rc = sh(cmd);
  INFO(read_file(log));
  REQUIRE(rc == 0);
  CHECK(read_file(out + "/table_6_2.csv") == before);
}
