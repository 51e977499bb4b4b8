// Bad dataset input is a data error naming the file (and the index line), never a crash.
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "test_dataset_support.h"

using namespace homesight;
namespace fs = std::filesystem;

namespace {

// A two-sample dataset to break.
std::string make_dataset(const test::TempDir& tmp) {
  const std::string dir = tmp / "data";
  const auto r = test::run_cli({"simulate", "--preset", "segmentation", "--frames", "2", "--out", dir});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return dir;
}

// The Error a call throws (fails the test when it throws nothing or something else).
template <class F>
Error error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    FAIL("expected homesight::Error, got: " << e.what());
  }
  FAIL("expected an error");
  return internal_error("unreachable");
}

// A one-sample dataset written by hand: `cloud` is the index's "cloud" value, `pcd` (when not
// empty) the bytes of DIR/cloud/x.pcd.
std::string hand_made(const test::TempDir& tmp, const std::string& pcd, const std::string& cloud = "cloud/x.pcd",
                      const std::string& extra = "") {
  const std::string dir = tmp / "ds";
  fs::create_directories(dir + "/cloud");
  if (!pcd.empty()) test::write_file(dir + "/cloud/x.pcd", pcd);
  test::write_file(dir + "/index.jsonl", "{\"id\":\"x\",\"cloud\":" + Json(cloud).dump() + extra + "}\n");
  return dir;
}

std::string u32(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

// The error reading the dataset's only sample gives; it must be a data error of that sample.
Error sample_error_of(const std::string& dir) {
  auto s = test::make_source("io.dataset", {{"path", dir}});
  REQUIRE(s.samples.size() == 1);
  const Error e = error_of([&] { s.frame(s.samples[0]); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.sample() == "x");
  CHECK(e.message().find("index.jsonl:1") != std::string::npos);
  return e;
}

void append(const std::string& path, const std::string& text) {
  std::ofstream os(path, std::ios::app);
  os << text;
}

}  // namespace

TEST_CASE("a directory without index.jsonl") {
  test::TempDir tmp("homesight-bad-dataset");
  auto s = test::make_source("io.dataset", {{"path", tmp.path()}}, false);
  const Error e = error_of([&] { s.source->enumerate(); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.message().find(tmp.path() + "/index.jsonl") != std::string::npos);
  CHECK(e.message().find("missing") != std::string::npos);
  auto nowhere = test::make_source("io.dataset", {{"path", tmp / "nowhere"}}, false);
  CHECK(error_of([&] { nowhere.source->enumerate(); }).message().find("not a directory") != std::string::npos);
}

TEST_CASE("a PCD listed in the index but missing fails that sample, naming the file and line") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string dir = make_dataset(tmp);
  fs::remove(dir + "/cloud/s001.pcd");
  auto s = test::make_source("io.dataset", {{"path", dir}});
  REQUIRE(s.samples.size() == 2);
  CHECK(s.frame(s.samples[0]).cloud);  // the other sample still reads
  const Error e = error_of([&] { s.frame(s.samples[1]); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.sample() == "s001");
  CHECK(e.message().find("cloud/s001.pcd") != std::string::npos);
  CHECK(e.message().find("missing") != std::string::npos);
  CHECK(e.message().find("index.jsonl:2") != std::string::npos);
}

TEST_CASE("a bad JSON line is a data error naming the file and line") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string dir = make_dataset(tmp);
  append(dir + "/index.jsonl", "{\"id\": \"s002\", \"cloud\": \n");
  auto s = test::make_source("io.dataset", {{"path", dir}}, false);
  const Error e = error_of([&] { s.source->enumerate(); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.message().find(dir + "/index.jsonl:3") != std::string::npos);
  CHECK(e.message().find("bad JSON") != std::string::npos);
}

TEST_CASE("index lines without an id or cloud, or with fields of the wrong type") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string dir = make_dataset(tmp);
  const std::string original = test::read_file(dir + "/index.jsonl");
  struct Case {
    std::string line, expect;
  };
  for (const Case& c :
       {Case{"{\"cloud\": \"cloud/s000.pcd\"}", "missing \"id\""}, Case{"{\"id\": \"x\"}", "missing \"cloud\""},
        Case{"[1, 2]", "a JSON object"},
        Case{"{\"id\": \"x\", \"cloud\": \"c.pcd\", \"view\": \"three\"}", "\"view\" must be an integer"},
        Case{"{\"id\": \"s000\", \"cloud\": \"cloud/s000.pcd\"}", "appears twice"}}) {
    test::write_file(dir + "/index.jsonl", original + c.line + "\n");
    auto s = test::make_source("io.dataset", {{"path", dir}}, false);
    const Error e = error_of([&] { s.source->enumerate(); });
    INFO(e.message());
    CHECK(e.message().find("index.jsonl:3") != std::string::npos);
    CHECK(e.message().find(c.expect) != std::string::npos);
  }
}

TEST_CASE("unreadable files and wrong label images name the file") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string dir = make_dataset(tmp);
  SUBCASE("a PCD that is not a PCD") {
    test::write_file(dir + "/cloud/s000.pcd", "this is not a point cloud\n");
    auto s = test::make_source("io.dataset", {{"path", dir}});
    const Error e = error_of([&] { s.frame(s.samples[0]); });
    CHECK(e.message().find("cloud/s000.pcd") != std::string::npos);
    CHECK(e.message().find("unreadable PCD") != std::string::npos);
    CHECK(e.message().find("not a PCD file") != std::string::npos);
  }
  SUBCASE("an 8-bit PNG where the 16-bit instance image should be") {
    fs::copy_file(dir + "/class/s000.png", dir + "/instance/s000.png", fs::copy_options::overwrite_existing);
    auto s = test::make_source("io.dataset", {{"path", dir}});
    const Error e = error_of([&] { s.frame(s.samples[0]); });
    CHECK(e.message().find("instance/s000.png") != std::string::npos);
    CHECK(e.message().find("16-bit") != std::string::npos);
  }
  SUBCASE("a PNG that is not a PNG") {
    test::write_file(dir + "/class/s001.png", "garbage");
    auto s = test::make_source("io.dataset", {{"path", dir}});
    const Error e = error_of([&] { s.frame(s.samples[1]); });
    CHECK(e.message().find("class/s001.png") != std::string::npos);
    CHECK(e.message().find("unreadable PNG") != std::string::npos);
  }
}

TEST_CASE("a failing sample in a run is skipped and reported, the others are read") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string dir = make_dataset(tmp);
  fs::remove(dir + "/cloud/s000.pcd");
  // Reading the broken dataset and writing it again: one sample fails, exit code 3.
  const std::string pipeline = tmp / "copy.yaml";
  test::write_file(pipeline, "pipeline: copy\nsources:\n  test: {type: io.dataset, params: {path: " + dir +
                                 "}}\nnodes:\n  out: {type: io.dataset_writer, params: {path: " + (tmp / "copy") +
                                 "}, inputs: {frame: source.frame}}\n");
  const auto r = test::run_cli({"run", pipeline, "--out", tmp / "run", "--no-cache"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 3);
  CHECK(fs::exists(tmp / "copy/cloud/s001.pcd"));
  CHECK_FALSE(fs::exists(tmp / "copy/cloud/s000.pcd"));
}

// Each of these once crashed, hung or exhausted memory in io.dataset, which used PCL's reader:
// it now reads clouds with io.pcd's (formats/pcd.cpp).
TEST_CASE("a 105-byte PCD claiming 65536 x 65536 points with POINTS 0 is a data error, not a segfault") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string pcd =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 65536\nHEIGHT 65536\nPOINTS 0\nDATA "
      "binary\n";
  REQUIRE(pcd.size() == 105);
  const std::string dir = hand_made(tmp, pcd, "cloud/x.pcd", ",\"width\":65536,\"height\":65536");
  const Error e = sample_error_of(dir);
  INFO(e.message());
  CHECK(e.message().find(dir + "/cloud/x.pcd") != std::string::npos);
  CHECK(e.message().find("does not equal POINTS") != std::string::npos);

  // The same through the CLI, as the report had it: the sample fails (exit 3), the process lives.
  const std::string pipeline = tmp / "read.yaml";
  test::write_file(pipeline, "pipeline: read\nsources:\n  test: {type: io.dataset, params: {path: " + dir +
                                 "}}\nnodes:\n  out: {type: io.dataset_writer, params: {path: " + (tmp / "copy") +
                                 "}, inputs: {frame: source.frame}}\n");
  const auto r = test::run_cli({"run", pipeline, "--out", tmp / "run", "--no-cache"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 3);
  CHECK(test::read_file(tmp / "run/errors.json").find("does not equal POINTS") != std::string::npos);
}

TEST_CASE("a 136-byte binary_compressed PCD claiming 2^28 points is refused before allocating") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::uint32_t raw = (1u << 28) * 12u;
  const std::string pcd =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 268435456\nHEIGHT 1\n"
      "POINTS 268435456\nDATA binary_compressed\n" +
      u32(4) + u32(raw) + std::string(4, '\0');
  const Error e = sample_error_of(hand_made(tmp, pcd));
  INFO(e.message());
  CHECK(e.message().find("cannot unpack to 3221225472 bytes") != std::string::npos);
}

TEST_CASE("a cloud or label path naming a directory or a FIFO is refused, not read forever") {
  test::TempDir tmp("homesight-bad-dataset");
  SUBCASE("a directory as the cloud") {
    const Error e = sample_error_of(hand_made(tmp, "", "cloud"));
    INFO(e.message());
    CHECK(e.message().find("is a directory") != std::string::npos);
  }
  SUBCASE("a FIFO as the cloud") {
    const std::string dir = hand_made(tmp, "", "cloud/fifo.pcd");
    REQUIRE(::mkfifo((dir + "/cloud/fifo.pcd").c_str(), 0600) == 0);
    const Error e = sample_error_of(dir);
    INFO(e.message());
    CHECK(e.message().find("not a regular file") != std::string::npos);
  }
  SUBCASE("a FIFO as the instance image") {
    const std::string all = make_dataset(tmp);
    fs::remove(all + "/instance/s000.png");
    REQUIRE(::mkfifo((all + "/instance/s000.png").c_str(), 0600) == 0);
    auto s = test::make_source("io.dataset", {{"path", all}});
    const Error e = error_of([&] { s.frame(s.samples[0]); });
    INFO(e.message());
    CHECK(e.message().find("instance/s000.png") != std::string::npos);
    CHECK(e.message().find("not a regular file") != std::string::npos);
  }
}

TEST_CASE("index paths that lead outside the dataset directory are refused unless allow_outside is set") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string all = make_dataset(tmp);  // tmp/data: a valid cloud to point at from outside
  const std::string dir = tmp / "ds";
  fs::create_directories(dir + "/cloud");
  auto refused = [&](const std::string& cloud, const std::string& key = "cloud") {
    std::string line = "{\"id\":\"x\",\"cloud\":" + Json(key == "cloud" ? cloud : "cloud/x.pcd").dump();
    if (key != "cloud") line += ",\"" + key + "\":" + Json(cloud).dump();
    test::write_file(dir + "/index.jsonl", line + "}\n");
    const Error e = sample_error_of(dir);
    INFO(e.message());
    CHECK(e.message().find("\"" + key + "\" leads outside the dataset directory") != std::string::npos);
    CHECK(e.message().find("allow_outside") != std::string::npos);
  };
  fs::copy_file(all + "/cloud/s000.pcd", dir + "/cloud/x.pcd");
  SUBCASE("'..'") { refused("../data/cloud/s000.pcd"); }
  SUBCASE("an absolute path") { refused("/etc/passwd"); }
  SUBCASE("a label image") { refused("../data/class/s000.png", "class"); }
  SUBCASE("a symlink inside the dataset that leads out") {
    fs::create_symlink(all + "/cloud/s000.pcd", dir + "/cloud/link.pcd");
    refused("cloud/link.pcd");
  }
  SUBCASE("a symlinked directory that leads out") {
    fs::create_directory_symlink(all + "/cloud", dir + "/elsewhere");
    refused("elsewhere/s000.pcd");
  }
  SUBCASE("'..' that stays inside, and a symlink that stays inside, are fine") {
    fs::create_symlink("x.pcd", dir + "/cloud/link.pcd");
    for (const char* path : {"cloud/../cloud/x.pcd", "cloud/link.pcd"}) {
      test::write_file(dir + "/index.jsonl", std::string("{\"id\":\"x\",\"cloud\":\"") + path + "\"}\n");
      auto s = test::make_source("io.dataset", {{"path", dir}});
      CHECK(s.frame(s.samples[0]).cloud->size() == 640u * 480u);
    }
  }
  SUBCASE("allow_outside: true reads them; a device is still refused") {
    test::write_file(dir + "/index.jsonl", "{\"id\":\"x\",\"cloud\":\"../data/cloud/s000.pcd\"}\n");
    auto s = test::make_source("io.dataset", {{"path", dir}, {"allow_outside", true}});
    CHECK(s.frame(s.samples[0]).cloud->size() == 640u * 480u);
    test::write_file(dir + "/index.jsonl", "{\"id\":\"x\",\"cloud\":\"/dev/zero\"}\n");
    auto z = test::make_source("io.dataset", {{"path", dir}, {"allow_outside", true}});
    const Error e = error_of([&] { z.frame(z.samples[0]); });
    INFO(e.message());
    CHECK(e.message().find("not a regular file") != std::string::npos);
  }
}

TEST_CASE("io.dataset_writer does not republish a cloud from outside the dataset under a sample's name") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string all = make_dataset(tmp);
  const std::string dir = tmp / "ds";
  fs::create_directories(dir);
  test::write_file(dir + "/index.jsonl", "{\"id\":\"x\",\"cloud\":\"../data/cloud/s000.pcd\"}\n");
  const std::string pipeline = tmp / "copy.yaml";
  test::write_file(pipeline, "pipeline: copy\nsources:\n  test: {type: io.dataset, params: {path: " + dir +
                                 "}}\nnodes:\n  out: {type: io.dataset_writer, params: {path: " + (tmp / "copy") +
                                 "}, inputs: {frame: source.frame}}\n");
  const auto r = test::run_cli({"run", pipeline, "--out", tmp / "run", "--no-cache"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 3);
  CHECK_FALSE(fs::exists(tmp / "copy/cloud/x.pcd"));
  CHECK(test::read_file(tmp / "run/errors.json").find("index.jsonl:1") != std::string::npos);
}

TEST_CASE("a camera_pose that is not a rigid transform is that sample's data error") {
  test::TempDir tmp("homesight-bad-dataset");
  const std::string all = make_dataset(tmp);
  const std::string dir = tmp / "ds";
  fs::create_directories(dir + "/cloud");
  fs::copy_file(all + "/cloud/s000.pcd", dir + "/cloud/x.pcd");
  for (const char* pose : {"[[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]", "[[1,0,0,1e30],[0,1,0,0],[0,0,1,0],[0,0,0,1]]",
                           "[[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "[[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"}) {
    test::write_file(dir + "/index.jsonl",
                     std::string("{\"id\":\"x\",\"cloud\":\"cloud/x.pcd\",\"camera_pose\":") + pose + "}\n");
    const Error e = sample_error_of(dir);
    INFO(pose << ": " << e.message());
    CHECK(e.message().find("camera_pose is not a rigid transform") != std::string::npos);
  }
  test::write_file(
      dir + "/index.jsonl",
      "{\"id\":\"x\",\"cloud\":\"cloud/x.pcd\",\"camera_pose\":[[0,-1,0,2],[1,0,0,3],[0,0,1,0.5],[0,0,0,1]]}\n");
  auto s = test::make_source("io.dataset", {{"path", dir}});
  CHECK(s.frame(s.samples[0]).has_pose);
}
