// Nothing lost (docs/reliability.md): a file whose name is not UTF-8 (Latin-1 from an old file system) ends
// up in sample ids and error messages; the run directory's JSON must still be written (U+FFFD in
// its place), not thrown away by the JSON library at the end of the run.
#include <filesystem>
#include <fstream>
#include <string>

#include "homesight/json.h"
#include "test_support.h"

using namespace homesight;
namespace fs = std::filesystem;

TEST_CASE("a corrupt PCD file named in Latin-1 costs its sample; results.json and errors.json are written") {
  test::TempDir tmp;
  fs::create_directories(tmp / "scans");
  const std::string latin1 = tmp / "scans/b\xe4r.pcd";  // "bär" in Latin-1: not UTF-8
  { std::ofstream(latin1) << "not a PCD file\n"; }
  {
    std::ofstream(tmp / "scans/good.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
                                             "1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
  }
  test::write_file(tmp / "p.yaml",
                   "pipeline: latin1\nsources:\n  test: {type: io.pcd, params: {path: '" + tmp / "scans" +
                       "'}}\nnodes:\n  range: {type: segmentation.distance_filter, inputs: {frame: source.frame}}\n");
  const auto r = test::run_cli({"run", tmp / "p.yaml", "--out", tmp / "run", "--no-cache", "--tap", "range.indices"});
  CHECK_MESSAGE(r.exit_code == 3, r.err);
  const Json errors = Json::parse(test::read_file(tmp / "run/errors.json"));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]["sample"] == "b\xef\xbf\xbdr");  // U+FFFD for the Latin-1 byte
  CHECK(Json::parse(test::read_file(tmp / "run/results.json"))["samples"] == 2);
}
