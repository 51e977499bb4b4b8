// scripts/reproduce.sh (issue 8 §3, docs/reproduce.md) end to end at its `tiny` scale: the three
// thesis sweeps (segmentation, nearest neighbour, network) run for real with `homesight sweep`,
// and every thesis table (table_4_2, table_5_1, table_6_1..6_3, table_A_1..A_12, .csv and .md)
// and summary.md exist with the thesis' rows and columns and sane values
// (scripts/reproduce_tables.py check), and a re-run resumes (every sweep point is skipped).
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

TEST_CASE("scripts/reproduce.sh --scale tiny writes every thesis table") {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) {
    MESSAGE("python3 not found: skipped");
    return;
  }
  TempDir tmp("homesight-reproduce");
  const std::string out = tmp / "reproduce";
  const std::string script = source_dir() + "/scripts/reproduce.sh";
  const std::string bin = binary_dir() + "/bin/homesight";
  const std::string log = tmp / "log.txt";
  const std::string cmd = "'" + script + "' --scale tiny --threads 2 --out '" + out + "' --bin '" + bin + "' > '" + log +
                          "' 2>&1";
  int rc = sh(cmd);
  INFO(read_file(log));
  REQUIRE(rc == 0);

  // Rows and columns of every table, numbers in range, summary.md's observations.
  const std::string check = tmp / "check.txt";
  rc = sh("python3 '" + source_dir() + "/scripts/reproduce_tables.py' check '" + out + "' > '" + check + "' 2>&1");
  INFO(read_file(check));
  CHECK(rc == 0);

  // The layouts the thesis' tables have, spot-checked here as well.
  auto t51 = lines_of(out + "/table_5_1.csv");
  REQUIRE(t51.size() == 16);
  CHECK(t51[0] == "features,offline,single_view_online,multi_view_online");
  CHECK(t51[1].rfind("SIFT,", 0) == 0);
  CHECK(t51[15].rfind("SIFT + TRGB + Hue + SPRH,", 0) == 0);
  auto t61 = lines_of(out + "/table_6_1.csv");
  REQUIRE(t61.size() == 9);
  CHECK(t61[0] == "feature,L2,chi-square,Jeffreys,squared chord");
  auto t62 = lines_of(out + "/table_6_2.csv");
  CHECK(t62.size() == 19);
  auto t42 = lines_of(out + "/table_4_2.csv");
  REQUIRE(t42.size() == 4);
  CHECK(t42[1].rfind("geometric,", 0) == 0);
  for (int i = 1; i <= 12; ++i) {
    CHECK(fs::exists(out + "/table_A_" + std::to_string(i) + ".csv"));
    CHECK(fs::exists(out + "/table_A_" + std::to_string(i) + ".md"));
  }
  const std::string summary = read_file(out + "/summary.md");
  CHECK(summary.find("Offline → online gap") != std::string::npos);
  CHECK(summary.find("thesis value: see Table") != std::string::npos);

  // Resumable: a second run skips every finished point and writes the same tables.
  const std::string before = read_file(out + "/table_6_2.csv");
  rc = sh(cmd);
  INFO(read_file(log));
  REQUIRE(rc == 0);
  CHECK(read_file(out + "/table_6_2.csv") == before);
}
