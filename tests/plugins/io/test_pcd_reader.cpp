// io.pcd: files, directories and globs of PCD files as Frames; every bad-input case is a data
// Error naming the file (never a crash); the real Kinect scans when ../shared/data/real exists.
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <filesystem>
#include <thread>

#include "io_test_util.h"

using namespace iotest;
namespace fs = std::filesystem;

namespace {

// A 4x3 organized XYZRGBA cloud; pixel i has z = 1 + i/10, colour (i, 2i, 3i); every 5th is NaN.
Frame::Cloud organized_cloud() {
  Frame::Cloud c(4, 3);
  for (std::size_t i = 0; i < c.size(); ++i) {
    auto& p = c[i];
    p.x = float(i) * 0.1f, p.y = -float(i) * 0.05f, p.z = 1.0f + float(i) / 10;
    if (i % 5 == 0) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    p.r = std::uint8_t(i), p.g = std::uint8_t(2 * i), p.b = std::uint8_t(3 * i), p.a = 200;
  }
  c.is_dense = false;
  return c;
}

std::string pcd_text(const std::string& fields, const std::string& types, const std::string& sizes, int points,
                     const std::string& body) {
  std::string counts;
  for (std::size_t i = 0, n = std::count(fields.begin(), fields.end(), ' ') + 1; i < n; ++i) counts += i ? " 1" : "1";
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts +
         "\nWIDTH " + std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) +
         "\nDATA ascii\n" + body;
}

NodeHarness pcd_source(const std::string& path, const std::string& extra = "") {
  return NodeHarness(registry(), "io.pcd", "path: " + q(path) + "\n" + extra);
}

// The data error reading `file` as the only sample of io.pcd produces.
Error read_error(const std::string& file) {
  auto h = pcd_source(file);
  auto samples = enumerate(h);
  REQUIRE(samples.size() == 1);
  return error_of([&] { read_one(h, samples[0]); });
}

}  // namespace

TEST_CASE("io.pcd reads an organized XYZRGBA file: points, colour, alpha, intrinsics, id and identity") {
  homesight::test::TempDir tmp;
  const std::string file = tmp / "scan_07.pcd";
  REQUIRE(pcl::io::savePCDFileBinaryCompressed(file, organized_cloud()) == 0);

  auto h = pcd_source(file, "fx: 500\nfy: 510\ncx: 1.5\ncy: 1.0");
  std::vector<SampleInfo> infos;
  auto frames = read_all(h, &infos);
  REQUIRE(frames.size() == 1);
  CHECK(infos[0].id == "scan_07");
  CHECK(contains(infos[0].identity, fs::absolute(file).string()));
  CHECK(contains(infos[0].identity, std::to_string(fs::file_size(file))));

  const Frame& f = frames[0];
  REQUIRE(f.cloud);
  CHECK(f.organized());
  CHECK(f.cloud->width == 4);
  CHECK(f.cloud->height == 3);
  CHECK(f.intrinsics.width == 4);
  CHECK(f.intrinsics.height == 3);
  CHECK(f.intrinsics.fx == 500.0);
  CHECK(f.intrinsics.fy == 510.0);
  CHECK(f.intrinsics.cx == 1.5);
  CHECK_FALSE(f.has_pose);
  const auto ref = organized_cloud();
  CHECK(count_nan(*f.cloud) == 3);  // pixels 0, 5, 10
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const auto &a = (*f.cloud)[i], &b = ref[i];
    CHECK(a.r == b.r);
    CHECK(a.b == b.b);
    CHECK(a.a == 200);  // the file stores rgba: alpha is kept
    if (std::isfinite(b.z)) CHECK(a.z == doctest::Approx(b.z));
  }
}

TEST_CASE("io.pcd converts x y z rgb (unorganized) keeping the colour, alpha 255; x y z only gets black") {
  homesight::test::TempDir tmp;
  pcl::PointCloud<pcl::PointXYZRGB> rgb;
  for (int i = 0; i < 5; ++i) {
    pcl::PointXYZRGB p;
    p.x = float(i), p.y = 0, p.z = 2, p.r = 10 + i, p.g = 20, p.b = 30;
    rgb.push_back(p);
  }
  REQUIRE(pcl::io::savePCDFileBinary(tmp / "rgb.pcd", rgb) == 0);
  homesight::test::write_file(tmp / "xyz.pcd", pcd_text("x y z", "F F F", "4 4 4", 2, "1 2 3\n4 5 nan\n"));

  auto h = pcd_source(tmp.path());
  std::vector<SampleInfo> infos;
  auto frames = read_all(h, &infos);
  REQUIRE(frames.size() == 2);
  CHECK(infos[0].id == "rgb");  // a directory is read in name order
  CHECK(infos[1].id == "xyz");
  const auto& c = *frames[0].cloud;
  CHECK_FALSE(frames[0].organized());
  CHECK(c.size() == 5);
  CHECK(frames[0].intrinsics.width == 5);
  CHECK(frames[0].intrinsics.height == 1);
  CHECK(c[3].r == 13);
  CHECK(c[3].g == 20);
  CHECK(c[3].b == 30);
  CHECK(c[3].a == 255);
  const auto& x = *frames[1].cloud;
  CHECK(x[0].z == 3.0f);
  CHECK(x[0].r == 0);
  CHECK(x[0].a == 255);
  CHECK(count_nan(x) == 1);
}

TEST_CASE("io.pcd reads other PCL point types (padding fields, normals, extra fields) in every encoding") {
  homesight::test::TempDir tmp;
  pcl::PointCloud<pcl::PointXYZRGBNormal> full;
  pcl::PointCloud<pcl::PointNormal> normals;
  pcl::PointCloud<pcl::PointXYZI> intensity;
  for (int i = 0; i < 7; ++i) {
    pcl::PointXYZRGBNormal p;
    p.x = float(i), p.y = 1, p.z = 2 + float(i), p.r = 9, p.g = std::uint8_t(i), p.b = 1;
    p.normal_x = 0, p.normal_y = 0, p.normal_z = 1, p.curvature = 0.5f;
    full.push_back(p);
    pcl::PointNormal n;
    n.x = float(i), n.y = 1, n.z = 2 + float(i), n.normal_x = 1, n.normal_y = n.normal_z = 0, n.curvature = 0;
    normals.push_back(n);
    pcl::PointXYZI q;
    q.x = float(i), q.y = 1, q.z = 2 + float(i), q.intensity = 100;
    intensity.push_back(q);
  }
  pcl::PCDWriter w;
  for (const std::string enc : {"ascii", "binary", "binary_compressed"}) {
    auto save = [&](const std::string& name, const auto& cloud) {
      const std::string f = tmp / (name + "_" + enc + ".pcd");
      if (enc == "ascii") REQUIRE(w.writeASCII(f, cloud) == 0);
      if (enc == "binary") REQUIRE(w.writeBinary(f, cloud) == 0);
      if (enc == "binary_compressed") REQUIRE(w.writeBinaryCompressed(f, cloud) == 0);
    };
    save("full", full);
    save("normals", normals);
    save("intensity", intensity);
  }
  auto h = pcd_source(tmp.path());
  std::vector<SampleInfo> infos;
  auto frames = read_all(h, &infos);
  REQUIRE(frames.size() == 9);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    CAPTURE(infos[k].id);
    const auto& c = *frames[k].cloud;
    REQUIRE(c.size() == 7);
    CHECK(c[4].x == 4.0f);
    CHECK(c[4].z == 6.0f);
    if (infos[k].id.rfind("full", 0) == 0) {
      CHECK(c[4].r == 9);
      CHECK(c[4].g == 4);
      CHECK(c[4].a == 255);
    } else {
      CHECK(c[4].r == 0);
    }
  }
}

TEST_CASE("io.pcd takes a glob; an empty match is a config error naming the path") {
  homesight::test::TempDir tmp;
  for (const char* n : {"a1", "a2", "b1"})
    REQUIRE(pcl::io::savePCDFileBinary(tmp / (std::string(n) + ".pcd"), organized_cloud()) == 0);
  homesight::test::write_file(tmp / "a3.txt", "not a cloud");  // globs keep only .pcd files
  {
    auto h = pcd_source(tmp / "a*");
    auto s = enumerate(h);
    REQUIRE(s.size() == 2);
    CHECK(s[0].id == "a1");
    CHECK(s[1].id == "a2");
  }
  for (const std::string& path : {tmp / "c*.pcd", tmp / "missing.pcd", tmp / "nodir/"}) {
    auto h = pcd_source(path);
    Error e = error_of([&] { enumerate(h); });
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(contains(e.message(), path));
    CHECK(e.param() == "path");
  }
  fs::create_directories(tmp / "empty");
  auto h = pcd_source(tmp / "empty");
  Error e = error_of([&] { enumerate(h); });
  CHECK(e.category() == ErrorCategory::Config);
  CHECK(contains(e.message(), "no *.pcd files"));
}

TEST_CASE("io.pcd refuses two files with the same stem (sample ids must be unique)") {
  homesight::test::TempDir tmp;
  fs::create_directories(tmp / "x");
  fs::create_directories(tmp / "y");
  REQUIRE(pcl::io::savePCDFileBinary(tmp / "x/s.pcd", organized_cloud()) == 0);
  REQUIRE(pcl::io::savePCDFileBinary(tmp / "y/s.pcd", organized_cloud()) == 0);
  auto h = pcd_source(tmp / "*/s.pcd");
  Error e = error_of([&] { enumerate(h); });
  CHECK(e.category() == ErrorCategory::Config);
  CHECK(contains(e.message(), "'s'"));
  CHECK(contains(e.message(), "x/s.pcd"));
  CHECK(contains(e.message(), "y/s.pcd"));
}

TEST_CASE("io.pcd: a file that disappears after enumerate is a data error for that sample only") {
  homesight::test::TempDir tmp;
  REQUIRE(pcl::io::savePCDFileBinary(tmp / "keep.pcd", organized_cloud()) == 0);
  REQUIRE(pcl::io::savePCDFileBinary(tmp / "gone.pcd", organized_cloud()) == 0);
  auto h = pcd_source(tmp.path());
  auto s = enumerate(h);
  REQUIRE(s.size() == 2);
  fs::remove(tmp / "gone.pcd");
  Error e = error_of([&] { read_one(h, s[0]); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.sample() == "gone");
  CHECK(contains(e.message(), "missing PCD file"));
  CHECK(contains(e.message(), tmp / "gone.pcd"));
  CHECK(read_one(h, s[1]).cloud->size() == 12);  // the other sample still reads
}

TEST_CASE("io.pcd: corrupt files are data errors naming the file, never a crash") {
  homesight::test::TempDir tmp;
  const std::string good = tmp / "good.pcd";
  REQUIRE(pcl::io::savePCDFileBinaryCompressed(good, organized_cloud()) == 0);
  const std::string bytes = homesight::test::read_file(good);
  const std::size_t body = bytes.find("DATA binary_compressed\n") + 23;
  REQUIRE(body > 23);

  struct Case {
    const char* name;
    std::string content;
    const char* why;
  };
  std::string huge = bytes;
  huge.replace(huge.find("WIDTH 4"), 7, "WIDTH 400000000");  // 400M x 3 = 1.2G points
  huge.replace(huge.find("POINTS 12"), 9, "POINTS 1200000000");
  std::string bad_block = bytes;
  bad_block[body + 4] = char(0x7f);  // uncompressed size no longer matches the header
  std::string lzf_garbage = bytes;
  for (std::size_t i = body + 8; i < lzf_garbage.size(); ++i) lzf_garbage[i] = char(0xff);
  const std::vector<Case> cases = {
      {"empty", "", "empty"},
      {"garbage", std::string(3000, '\x9c'), "not a PCD file"},
      {"header_only", bytes.substr(0, 60), "before its DATA line"},
      {"truncated", bytes.substr(0, body + 20), "truncated"},
      {"no_block", bytes.substr(0, body + 3), "truncated"},
      {"huge", huge, "implausibly large"},
      {"bad_block", bad_block, "unpacks to"},
      {"lzf_garbage", lzf_garbage, "corrupt LZF data"},
      {"short_line", pcd_text("x y z", "F F F", "4 4 4", 3, "1 2 3\n4 5\n6 7 8\n"), "line 13 has 2 values"},
      {"not_number", pcd_text("x y z", "F F F", "4 4 4", 2, "1 2 3\nfoo 5 6\n"), "'foo' is not a number"},
      {"few_points", pcd_text("x y z", "F F F", "4 4 4", 3, "1.0 2.0 3.0\n"), "1 points but its header says 3"},
      {"many_points", pcd_text("x y z", "F F F", "4 4 4", 1, "1 2 3\n4 5 6\n"),
       "more than 1 points but its header says 1"},
      {"ascii_truncated", pcd_text("x y z", "F F F", "4 4 4", 3, "1 2 3\n"), "cannot hold 3 points of 3 values"},
      {"bad_element", pcd_text("x y z w", "F F F F", "4 4 4 2", 1, "1 2 3 4\n"),
       "TYPE F and SIZE 2, which PCD does not define"},
      {"int_range", pcd_text("x y z k", "F F F U", "4 4 4 1", 1, "1 2 3 300\n"),
       "'300' is not a 8-bit integer (field 'k')"},
      {"negative_unsigned", pcd_text("x y z k", "F F F U", "4 4 4 2", 1, "1 2 3 -1\n"), "'-1' is not a 16-bit integer"},
      {"float_range", pcd_text("x y z", "F F F", "4 4 4", 1, "1 2 1e39\n"), "'1e39' is not a number"},
      {"double_xyz", pcd_text("x y z", "F F F", "8 8 8", 1, "1 2 3\n"), "not a 32-bit float"},
      {"no_z", pcd_text("x y", "F F", "4 4", 1, "1 2\n"), "no 'z' field"},
      {"mismatch", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
       "different numbers"},
      {"zero", pcd_text("x y z", "F F F", "4 4 4", 0, ""), "no points"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.name);
    const std::string file = tmp / (std::string(c.name) + ".pcd");
    homesight::test::write_file(file, c.content);
    Error e = read_error(file);
    CHECK(e.category() == ErrorCategory::Data);
    CHECK(e.sample() == c.name);
    CHECK(contains(e.message(), file));
    CHECK_MESSAGE(contains(e.message(), c.why), e.message());
  }
}

TEST_CASE("io.pcd pose_file: poses per sample id; a bad line fails only its sample, naming file and line") {
  homesight::test::TempDir tmp;
  for (const char* n : {"a", "b", "c"})
    REQUIRE(pcl::io::savePCDFileBinary(tmp / (std::string(n) + ".pcd"), organized_cloud()) == 0);
  const std::string poses = tmp / "poses.txt";
  homesight::test::write_file(poses,
                              "# id tx ty tz qx qy qz qw\na 1 2 3 0 0 0.7071068 0.7071068\n\nb 1 2 3 0 0 oops 1\n");
  auto h = pcd_source(tmp / "*.pcd", "pose_file: " + q(poses));
  auto s = enumerate(h);
  REQUIRE(s.size() == 3);
  Frame a = read_one(h, s[0]);
  CHECK(a.has_pose);
  CHECK(a.camera_pose.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  // 90 degrees about z: x goes to y.
  CHECK((a.camera_pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-6));
  Error e = error_of([&] { read_one(h, s[1]); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(contains(e.message(), poses + ":4"));
  CHECK(contains(e.message(), "'oops'"));
  CHECK_FALSE(read_one(h, s[2]).has_pose);  // no line: no pose

  auto missing = pcd_source(tmp / "*.pcd", "pose_file: " + q(tmp / "nope.txt"));
  CHECK(error_of([&] { enumerate(missing); }).category() == ErrorCategory::Config);
}

TEST_CASE("io.pcd identity changes when the file changes (the cache keys on it)") {
  homesight::test::TempDir tmp;
  const std::string file = tmp / "s.pcd";
  REQUIRE(pcl::io::savePCDFileBinary(file, organized_cloud()) == 0);
  auto h = pcd_source(file);
  const std::string before = enumerate(h)[0].identity;
  CHECK(enumerate(h)[0].identity == before);
  fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(5));
  CHECK(enumerate(h)[0].identity != before);
}

TEST_CASE("io.pcd on the real Kinect scans in ../shared/data/real/pcl") {
  const std::string real = homesight::test::real_data_dir();
  if (real.empty()) {
    MESSAGE("skipped: ../shared/data/real is not on this machine");
    return;
  }
  // NaN counts computed once, independently of PCL, by decoding the files' LZF blocks with a
  // small Python script (z block, isnan).
  const std::map<std::string, std::size_t> nans = {{"frame_20121214T142255.814212", 35625},
                                                   {"milk_cartoon_all_small_clorox", 65793},
                                                   {"region_growing_rgb_tutorial", 47353},
                                                   {"table_scene_mug_stereo_textured", 97920},
                                                   {"milk_color", 0}};
  auto h = pcd_source(real + "/pcl");
  std::vector<SampleInfo> infos;
  auto frames = read_all(h, &infos);
  REQUIRE(frames.size() == 5);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    CAPTURE(infos[i].id);
    REQUIRE(nans.count(infos[i].id));
    const auto& c = *frames[i].cloud;
    CHECK(count_nan(c) == nans.at(infos[i].id));
    if (infos[i].id == "milk_color") {
      CHECK(c.size() == 13704);
      CHECK_FALSE(frames[i].organized());
      continue;
    }
    CHECK(frames[i].organized());
    CHECK(c.width == 640);
    CHECK(c.height == 480);
    CHECK(frames[i].intrinsics.width == 640);
    // Real colour: not all black, opaque.
    std::size_t coloured = 0;
    for (const auto& p : c) coloured += (p.r | p.g | p.b) != 0;
    CHECK(coloured > c.size() / 2);
    CHECK(c[c.size() / 2].a == 255);
  }
}
