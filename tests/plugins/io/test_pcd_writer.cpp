// io.pcd_writer: round trips through io.pcd in every format, one file per segment, atomic
// writes (no temp files left), report(), and bad segment indices as data errors.
#include <pcl/io/pcd_io.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>

#include "algorithms/formats/pcd.h"
#include "homesight/types/segment.h"
#include "io_test_util.h"

using namespace iotest;
using homesight::Error;
using homesight::Json;
namespace io = homesight::io;
namespace test = homesight::test;
using homesight::Segment;
using homesight::Segments;
using homesight::Value;
namespace fs = std::filesystem;

namespace {

Frame test_frame() {
  auto c = pcl::make_shared<Frame::Cloud>(6, 4);
  for (std::size_t i = 0; i < c->size(); ++i) {
    auto& p = (*c)[i];
    p.x = 0.01f * float(i), p.y = 0.5f - 0.02f * float(i), p.z = 1.25f + 0.125f * float(i % 7);
    if (i % 4 == 1) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    p.r = std::uint8_t(10 * i), p.g = std::uint8_t(255 - i), p.b = std::uint8_t(7 * i), p.a = 255;
  }
  c->is_dense = false;
  Frame f;
  f.cloud = c;
  f.intrinsics.width = 6, f.intrinsics.height = 4;
  return f;
}

SampleInfo sample(const std::string& id) {
  SampleInfo s;
  s.id = id;
  return s;
}

void check_same_points(const Frame::Cloud& a, const Frame::Cloud& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CAPTURE(i);
    CHECK(std::isfinite(a[i].z) == std::isfinite(b[i].z));
    if (std::isfinite(a[i].z)) {
      CHECK(a[i].x == doctest::Approx(b[i].x).epsilon(1e-6));
      CHECK(a[i].z == doctest::Approx(b[i].z).epsilon(1e-6));
    }
    CHECK(a[i].r == b[i].r);
    CHECK(a[i].g == b[i].g);
    CHECK(a[i].b == b[i].b);
  }
}

}  // namespace

TEST_CASE("io.pcd_writer round trip through io.pcd in each format keeps organization, NaNs and colour") {
  for (const std::string format : {"binary_compressed", "binary", "ascii"}) {
    CAPTURE(format);
    homesight::test::TempDir tmp;
    NodeHarness w(registry(), "io.pcd_writer", "dir: " + q(tmp / "out") + "\nformat: " + format);
    const Frame f = test_frame();
    w.sample(sample("view_3")).input("frame", Value::make(f));
    w.process();
    CHECK(list_dir(tmp / "out") == std::vector<std::string>{"view_3.pcd"});  // no temp file left
    CHECK(contains(homesight::test::read_file(tmp / "out/view_3.pcd"), "DATA " + format));
    CHECK(w.node().report()["files_written"] == 1);

    NodeHarness r(registry(), "io.pcd", "path: " + q(tmp / "out"));
    std::vector<SampleInfo> infos;
    auto back = read_all(r, &infos);
    REQUIRE(back.size() == 1);
    CHECK(infos[0].id == "view_3");
    CHECK(back[0].organized());
    CHECK(back[0].cloud->width == 6);
    CHECK(back[0].cloud->height == 4);
    check_same_points(*back[0].cloud, *f.cloud);
  }
}

TEST_CASE("io.pcd_writer with segments writes one file per non-empty segment with only its points") {
  homesight::test::TempDir tmp;
  NodeHarness w(registry(), "io.pcd_writer", "dir: " + q(tmp.path()));
  const Frame f = test_frame();
  Segments segs(3);
  segs[0].indices = {0, 2, 3, 4};
  // segs[1] empty: skipped, numbering kept
  segs[2].indices = {23, 22};
  w.sample(sample("a/b")).input("frame", Value::make(f)).input("segments", Value::make(segs));
  w.process();
  CHECK(list_dir(tmp.path()) == std::vector<std::string>{"a_b_seg0.pcd", "a_b_seg2.pcd"});  // '/' made safe
  CHECK(w.node().report()["files_written"] == 2);

  pcl::PointCloud<pcl::PointXYZRGBA> s2;
  REQUIRE(pcl::io::loadPCDFile(tmp / "a_b_seg2.pcd", s2) == 0);
  REQUIRE(s2.size() == 2);
  CHECK(s2[0].z == doctest::Approx((*f.cloud)[23].z));
  CHECK(s2[1].r == (*f.cloud)[22].r);

  w.node().reset();
  CHECK(w.node().report()["files_written"] == 0);

  Segments bad(1);
  bad[0].indices = {1, 24};
  w.sample(sample("x")).input("frame", Value::make(f)).input("segments", Value::make(bad));
  Error e = error_of([&] { w.process(); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.sample() == "x");
  CHECK(contains(e.message(), "index 24"));
}

TEST_CASE("io.pcd_writer overwrites atomically and reports a frame without a cloud") {
  homesight::test::TempDir tmp;
  NodeHarness w(registry(), "io.pcd_writer", "dir: " + q(tmp.path()) + "\nformat: binary");
  Frame f = test_frame();
  w.sample(sample("s")).input("frame", Value::make(f));
  w.process();
  auto c = pcl::make_shared<Frame::Cloud>(*f.cloud);
  (*c)[0].r = 99;
  f.cloud = c;
  w.sample(sample("s")).input("frame", Value::make(f));
  w.process();
  CHECK(list_dir(tmp.path()) == std::vector<std::string>{"s.pcd"});
  pcl::PointCloud<pcl::PointXYZRGBA> back;
  REQUIRE(pcl::io::loadPCDFile(tmp / "s.pcd", back) == 0);
  CHECK(back[0].r == 99);

  w.sample(sample("empty")).input("frame", Value::make(Frame{}));
  Error e = error_of([&] { w.process(); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.sample() == "empty");
}

TEST_CASE("io.pcd_writer: a directory it cannot create is a data error naming it") {
  homesight::test::TempDir tmp;
  homesight::test::write_file(tmp / "file", "x");
  NodeHarness w(registry(), "io.pcd_writer", "dir: " + q(tmp / "file/sub"));
  w.sample(sample("s")).input("frame", Value::make(test_frame()));
  Error e = error_of([&] { w.process(); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(contains(e.message(), tmp / "file/sub"));
}

TEST_CASE("the PCD bytes are PCL's own in every format") {
  Frame::Cloud cloud(4, 3);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = cloud[i];
    p.x = 0.1f * float(i), p.y = -1.0f / float(i + 1), p.z = i == 5 ? std::numeric_limits<float>::quiet_NaN() : 2.5f;
    p.r = std::uint8_t(10 * i), p.g = 7, p.b = 200, p.a = std::uint8_t(255 - i);
  }
  test::TempDir tmp;
  pcl::PCDWriter w;
  REQUIRE(w.writeBinaryCompressed(tmp / "c.pcd", cloud) == 0);
  REQUIRE(w.writeBinary(tmp / "b.pcd", cloud) == 0);
  REQUIRE(w.writeASCII(tmp / "a.pcd", cloud, 8) == 0);
  CHECK(io::pcd::encode(cloud, io::pcd::Format::BinaryCompressed) == test::read_file(tmp / "c.pcd"));
  CHECK(io::pcd::encode(cloud, io::pcd::Format::Binary) == test::read_file(tmp / "b.pcd"));
  CHECK(io::pcd::encode(cloud, io::pcd::Format::Ascii) == test::read_file(tmp / "a.pcd"));
}

TEST_CASE("an ascii PCD that does not fit on the disk is an error with the reason, not a short file") {
  // PCL's ascii writer ignored the failed write and the truncated file counted as written.
  Frame::Cloud cloud(200, 100);
  for (auto& p : cloud) p.x = p.y = p.z = 1.2345678f;
  test::TempDir tmp;
  const std::string path = tmp / "full.pcd";
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit lim = old;
  lim.rlim_cur = 64 * 1024;  // the cloud needs about 700 KB
  setrlimit(RLIMIT_FSIZE, &lim);
  std::string message;
  try {
    io::pcd::save(path, cloud, io::pcd::Format::Ascii);
  } catch (const Error& e) {
    message = e.message();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  INFO(message);
  CHECK(message.find("cannot write " + path + ": File too large") == 0);
  CHECK_FALSE(std::filesystem::exists(path));
}

TEST_CASE(
    "a full disk in a run: the write is that sample's data error with the reason; errors.json and results.json are "
    "written") {
  test::TempDir tmp;
  // A 200 x 100 cloud: about 700 KB as ascii, past the 256 KB the run may write per file.
  Frame::Cloud cloud(200, 100);
  for (auto& p : cloud) p.x = p.y = p.z = 1.2345678f;
  io::pcd::save(tmp / "in/a.pcd", cloud, io::pcd::Format::Binary);
  test::write_file(tmp / "p.yaml", "pipeline: full\nsources:\n  test: {type: io.pcd, params: {path: " + q(tmp / "in") +
                                       "}}\nnodes:\n  out: {type: io.pcd_writer, params: {dir: " + q(tmp / "out") +
                                       ", format: ascii}, inputs: {frame: source.frame}}\n");
  // RLIMIT_FSIZE plays the full disk (dash counts 512-byte blocks); SIGXFSZ ignored, so the
  // write fails with EFBIG instead of killing the process.
  const auto r =
      test::run_cli({"run", tmp / "p.yaml", "--out", tmp / "run", "--no-cache"}, "trap '' XFSZ; ulimit -f 512;");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 3);
  const Json errors = Json::parse(test::read_file(tmp / "run/errors.json"));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]["sample"] == "a");
  CHECK(errors[0]["category"] == "data");
  CHECK(errors[0]["message"].get<std::string>().find("File too large") != std::string::npos);
  CHECK(Json::parse(test::read_file(tmp / "run/results.json"))["failed"] == 1);
  CHECK_FALSE(fs::exists(tmp / "out/a.pcd"));
}
