// io.rgbd: TUM RGB-D, slambook, 7-Scenes, plain folders and single pairs on small generated
// fixtures (back-projection checked pixel by pixel), every bad-input case as a data error naming
// the file (and line), and the real TUM and slambook frames when ../shared/data/real exists.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io_test_util.h"

using namespace iotest;
namespace fs = std::filesystem;

namespace {

constexpr int W = 8, H = 6;

std::vector<std::uint8_t> colour_pixels(int tag) {
  std::vector<std::uint8_t> px;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) px.insert(px.end(), {std::uint8_t(20 * u), std::uint8_t(30 * v), std::uint8_t(tag)});
  return px;
}
// Depth units: 1000 + 10 u + 50 v, with holes (0) at the two corners.
std::uint16_t depth_value(int u, int v) {
  if ((u == 0 && v == 0) || (u == W - 1 && v == H - 1)) return 0;
  return std::uint16_t(1000 + 10 * u + 50 * v);
}
std::vector<std::uint16_t> depth_pixels(int offset = 0) {
  std::vector<std::uint16_t> px;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) px.push_back(depth_value(u, v) ? std::uint16_t(depth_value(u, v) + offset) : 0);
  return px;
}

void write_pair(const std::string& colour, const std::string& depth, int tag = 7, int offset = 0) {
  write_rgb_png(colour, colour_pixels(tag), W, H);
  if (depth.size() > 4 && depth.substr(depth.size() - 4) == ".pgm")
    write_pgm16(depth, depth_pixels(offset), W, H);
  else
    write_gray16_png(depth, depth_pixels(offset), W, H);
}

NodeHarness rgbd(const std::string& yaml) { return NodeHarness(registry(), "io.rgbd", yaml); }

// Checks the back-projection of the generated pair with the given scale and intrinsics.
void check_cloud(const Frame& f, double scale, double fx, double fy, double cx, double cy, int tag = 7,
                 int offset = 0) {
  REQUIRE(f.cloud);
  REQUIRE(f.organized());
  CHECK(f.cloud->width == W);
  CHECK(f.cloud->height == H);
  CHECK(f.intrinsics.width == W);
  CHECK(f.intrinsics.fx == fx);
  CHECK(count_nan(*f.cloud) == 2);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const auto& p = (*f.cloud)[std::size_t(v) * W + u];
      CHECK(p.r == 20 * u);
      CHECK(p.g == 30 * v);
      CHECK(p.b == tag);
      CHECK(p.a == 255);
      if (!depth_value(u, v)) {
        CHECK(std::isnan(p.z));
        continue;
      }
      const double z = (depth_value(u, v) + offset) / scale;
      CHECK(p.z == doctest::Approx(z));
      CHECK(p.x == doctest::Approx((u - cx) * z / fx));
      CHECK(p.y == doctest::Approx((v - cy) * z / fy));
    }
}

Error sample_error(NodeHarness& h, const SampleInfo& s) {
  Error e = error_of([&] { read_one(h, s); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.sample() == s.id);
  return e;
}

}  // namespace

TEST_CASE("io.rgbd TUM layout: nearest-timestamp association, depth / 5000, interpolated ground truth") {
  homesight::test::TempDir tmp;
  const std::string d = tmp / "freiburg_test";
  for (const char* t : {"1.000", "1.100", "1.110", "1.500"})
    write_rgb_png(d + "/rgb/" + t + ".png", colour_pixels(7), W, H);
  for (const char* t : {"1.005", "1.104", "1.300"}) write_gray16_png(d + "/depth/" + t + ".png", depth_pixels(), W, H);
  homesight::test::write_file(d + "/rgb.txt",
                              "# color images\n# timestamp filename\n1.000 rgb/1.000.png\n1.100 rgb/1.100.png\n"
                              "1.110 rgb/1.110.png\n1.500 rgb/1.500.png\n");
  homesight::test::write_file(d + "/depth.txt",
                              "# depth maps\n1.005 depth/1.005.png\n1.104 depth/1.104.png\n1.300 depth/1.300.png\n");
  homesight::test::write_file(d + "/groundtruth.txt",
                              "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n0.990 0 0 0 0 0 0 1\n"
                              "1.010 2 0 0 0 0 0.3826834 0.9238795\n1.095 1 2 3 0 0 0\n1.105 1 2 3 0 0 0 1\n");
  auto h = rgbd("path: " + q(d) + "\nfx: 10\nfy: 12\ncx: 3.5\ncy: 2.5");
  auto s = enumerate(h);
  // 1.100 takes depth 1.104 (closer than 1.110 is), so 1.110 has none left; 1.500 has none near.
  REQUIRE(s.size() == 2);
  CHECK(s[0].id == "1.000");
  CHECK(s[1].id == "1.100");
  CHECK(s[0].sequence == "freiburg_test");
  CHECK(s[0].meta["depth"].get<std::string>() == d + "/depth/1.005.png");
  CHECK(s[1].meta["depth"].get<std::string>() == d + "/depth/1.104.png");

  Frame f = read_one(h, s[0]);
  check_cloud(f, 5000.0, 10, 12, 3.5, 2.5);
  CHECK(f.timestamp == doctest::Approx(1.0));
  REQUIRE(f.has_pose);
  // Halfway between the poses at 0.990 and 1.010: translation (1, 0, 0), 22.5 degrees about z.
  CHECK(f.camera_pose.translation().isApprox(Eigen::Vector3d(1, 0, 0), 1e-9));
  const double angle = Eigen::AngleAxisd(f.camera_pose.linear()).angle();
  CHECK(angle == doctest::Approx(M_PI / 8).epsilon(1e-6));

  // The ground-truth line just before 1.100 is bad: that sample fails, naming file and line.
  Error e = sample_error(h, s[1]);
  CHECK(contains(e.message(), d + "/groundtruth.txt:5"));
  CHECK(contains(e.message(), "expected 7 numbers"));
}

TEST_CASE("io.rgbd TUM layout: a malformed rgb.txt line is a config error with file and line") {
  homesight::test::TempDir tmp;
  homesight::test::write_file(tmp / "rgb.txt", "# x\n1.0 rgb/a.png\nnot-a-time rgb/b.png\n");
  homesight::test::write_file(tmp / "depth.txt", "1.0 depth/a.png\n");
  auto h = rgbd("path: " + q(tmp.path()));
  Error e = error_of([&] { enumerate(h); });
  CHECK(e.category() == ErrorCategory::Config);
  CHECK(contains(e.message(), tmp / "rgb.txt:3"));
}

TEST_CASE("io.rgbd slambook layout: numeric frame order, depth in mm, pose.txt line k for frame k") {
  homesight::test::TempDir tmp;
  const std::string d = tmp / "joinMap";
  for (int n : {1, 2, 10})
    write_pair(d + "/color/" + std::to_string(n) + ".png", d + "/depth/" + std::to_string(n) + ".pgm", n, n);
  homesight::test::write_file(d + "/pose.txt", "0.1 0.2 0.3 0 0 0 1\n-1 0 2 0.7071068 0 0 0.7071068\n1 2 3 0 0 0 0\n");
  auto h = rgbd("path: " + q(d) + "\nfx: 518\nfy: 519\ncx: 325.5\ncy: 253.5");
  auto s = enumerate(h);
  REQUIRE(s.size() == 3);
  CHECK(s[0].id == "1");
  CHECK(s[1].id == "2");
  CHECK(s[2].id == "10");
  CHECK(s[2].view == 10);
  CHECK(s[0].meta["layout"] == "slambook");

  Frame f1 = read_one(h, s[0]);
  check_cloud(f1, 1000.0, 518, 519, 325.5, 253.5, 1, 1);
  REQUIRE(f1.has_pose);
  CHECK(f1.camera_pose.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  Frame f2 = read_one(h, s[1]);
  CHECK((f2.camera_pose.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-6));  // 90° about x

  Error e = sample_error(h, s[2]);
  CHECK(contains(e.message(), d + "/pose.txt:3"));
  CHECK(contains(e.message(), "quaternion is zero"));

  // Fewer pose lines than frames: the frame without one is a data error saying so.
  homesight::test::write_file(d + "/pose.txt", "0 0 0 0 0 0 1\n\n0 0 0 0 0 0 1\n");
  auto h2 = rgbd("path: " + q(d) + "\nlayout: slambook");
  auto s2 = enumerate(h2);
  CHECK(read_one(h2, s2[1]).has_pose);
  CHECK(contains(sample_error(h2, s2[2]).message(), "has 2 pose lines"));
}

TEST_CASE("io.rgbd 7-Scenes layout: seq folders, 4x4 pose files, 65535 = no depth") {
  homesight::test::TempDir tmp;
  const std::string d = tmp / "chess";
  write_pair(d + "/seq-01/frame-000000.color.png", d + "/seq-01/frame-000000.depth.png");
  write_pair(d + "/seq-01/frame-000001.color.png", d + "/seq-01/frame-000001.depth.png");
  auto px = depth_pixels();
  px[1] = 65535;
  write_gray16_png(d + "/seq-02/frame-000000.depth.png", px, W, H);
  write_rgb_png(d + "/seq-02/frame-000000.color.png", colour_pixels(7), W, H);
  homesight::test::write_file(d + "/seq-01/frame-000000.pose.txt", "0 -1 0 0.5\n1 0 0 0.25\n0 0 1 -1\n0 0 0 1\n");
  homesight::test::write_file(d + "/seq-01/frame-000001.pose.txt", "1 0 0 0\n0 1 0 0\n0 0 1 x\n0 0 0 1\n");
  homesight::test::write_file(d + "/seq-02/frame-000000.pose.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n");
  auto h = rgbd("path: " + q(d));
  auto s = enumerate(h);
  REQUIRE(s.size() == 3);
  CHECK(s[0].id == "seq-01_frame-000000");
  CHECK(s[0].sequence == "seq-01");
  CHECK(s[1].view == 1);
  CHECK(s[2].id == "seq-02_frame-000000");

  Frame f = read_one(h, s[0]);
  check_cloud(f, 1000.0, 525, 525, 319.5, 239.5);
  REQUIRE(f.has_pose);
  CHECK(f.camera_pose.translation().isApprox(Eigen::Vector3d(0.5, 0.25, -1)));
  CHECK((f.camera_pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-9));

  Error e1 = sample_error(h, s[1]);
  CHECK(contains(e1.message(), d + "/seq-01/frame-000001.pose.txt:3"));
  CHECK(contains(e1.message(), "'x'"));
  Error e2 = sample_error(h, s[2]);
  CHECK(contains(e2.message(), "frame-000000.pose.txt"));
  CHECK(contains(e2.message(), "needs 4 rows"));

  // Without its pose file, the 65535 hole is NaN like the zeros.
  fs::remove(d + "/seq-02/frame-000000.pose.txt");
  auto h2 = rgbd("path: " + q(d + "/seq-02") + "\nlayout: sevenscenes");
  auto s2 = enumerate(h2);
  REQUIRE(s2.size() == 1);
  CHECK(s2[0].id == "frame-000000");
  Frame f2 = read_one(h2, s2[0]);
  CHECK_FALSE(f2.has_pose);
  CHECK(count_nan(*f2.cloud) == 3);
}

TEST_CASE("io.rgbd plain folder pairs and explicit pairs; depth limits") {
  homesight::test::TempDir tmp;
  write_pair(tmp / "1.png", tmp / "1_depth.png");
  write_pair(tmp / "TUM_color.png", tmp / "TUM_depth.png", 9);
  write_gray16_png(tmp / "lonely_depth.png", depth_pixels(), W, H);
  auto h = rgbd("path: " + q(tmp.path()) + "\ndepth_scale: 2000");
  auto s = enumerate(h);
  REQUIRE(s.size() == 3);
  CHECK(s[0].id == "1");
  CHECK(s[1].id == "TUM");
  CHECK(s[2].id == "lonely");
  check_cloud(read_one(h, s[0]), 2000.0, 525, 525, 319.5, 239.5);
  check_cloud(read_one(h, s[1]), 2000.0, 525, 525, 319.5, 239.5, 9);
  CHECK(contains(sample_error(h, s[2]).message(), "no colour image for depth image " + tmp / "lonely_depth.png"));

  // min/max depth: 1000 + 10u + 50v mm; keep 1.1 m .. 1.2 m.
  auto lim =
      rgbd("color: " + q(tmp / "1.png") + "\ndepth: " + q(tmp / "1_depth.png") + "\nmin_depth: 1.1\nmax_depth: 1.2");
  auto ls = enumerate(lim);
  REQUIRE(ls.size() == 1);
  CHECK(ls[0].id == "1");
  Frame f = read_one(lim, ls[0]);
  std::size_t kept = 0;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double z = depth_value(u, v) / 1000.0;
      const bool want = depth_value(u, v) && z >= 1.1 && z <= 1.2;
      CHECK(std::isfinite((*f.cloud)[std::size_t(v) * W + u].z) == want);
      kept += want;
    }
  CHECK(kept > 0);
}

TEST_CASE("io.rgbd bad input: missing files, unreadable PNG, size mismatch, 8-bit depth — data errors naming files") {
  homesight::test::TempDir tmp;
  write_pair(tmp / "c.png", tmp / "d.png");
  write_rgb_png(tmp / "small.png", std::vector<std::uint8_t>(4 * 3 * 3, 5), 4, 3);
  write_gray16_png(tmp / "small_depth.png", std::vector<std::uint16_t>(4 * 3, 1000), 4, 3);
  write_gray8_png(tmp / "d8.png", std::vector<std::uint8_t>(W * H, 9), W, H);
  const std::string broken = fixtures() + "/broken.png", text = fixtures() + "/not_a_png.png";
  struct Case {
    std::string color, depth, want;
  };
  const std::vector<Case> cases = {
      {tmp / "nope.png", tmp / "d.png", "missing colour image " + tmp / "nope.png"},
      {tmp / "c.png", tmp / "nope_depth.png", "missing depth image " + tmp / "nope_depth.png"},
      {broken, tmp / "d.png", "unreadable colour image " + broken},
      {tmp / "c.png", text, "unreadable depth image " + text},
      {tmp / "c.png", tmp / "small_depth.png", "is 8x6 but depth image " + tmp / "small_depth.png" + " is 4x3"},
      {tmp / "small.png", tmp / "d.png", "colour image " + tmp / "small.png" + " is 4x3"},
      {tmp / "c.png", tmp / "d8.png", "must be single-channel 16-bit"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.want);
    auto h = rgbd("color: " + q(c.color) + "\ndepth: " + q(c.depth));
    auto s = enumerate(h);
    REQUIRE(s.size() == 1);
    Error e = sample_error(h, s[0]);
    CHECK_MESSAGE(contains(e.message(), c.want), e.message());
  }
}

TEST_CASE("io.rgbd configuration errors") {
  homesight::test::TempDir tmp;
  auto check = [](const std::string& yaml, const std::string& param, const std::string& want) {
    CAPTURE(yaml);
    auto h = rgbd(yaml);
    Error e = error_of([&] { enumerate(h); });
    CHECK(e.category() == ErrorCategory::Config);
    CHECK(e.param() == param);
    CHECK_MESSAGE(contains(e.message(), want), e.message());
  };
  check("", "path", "set path");
  check("color: a.png", "depth", "set both color and depth");
  check("path: " + q(tmp.path()) + "\ncolor: a.png\ndepth: b.png", "path", "not both");
  check("color: a.png\ndepth: b.png\nlayout: tum", "layout", "use layout auto or pairs");
  check("path: " + q(tmp / "none"), "path", "does not exist");
  check("path: " + q(tmp.path()), "path", "no colour + depth pairs");
  check("path: " + q(tmp.path()) + "\nlayout: tum", "path", "missing " + tmp / "rgb.txt");
}

TEST_CASE("io.rgbd on the real slambook and TUM frames in ../shared/data/real") {
  const std::string real = homesight::test::real_data_dir();
  if (real.empty()) {
    MESSAGE("skipped: ../shared/data/real is not on this machine");
    return;
  }
  SUBCASE("slambook ch5 joinMap: 5 frames with poses; frame 1's pose is pose.txt line 1") {
    const std::string d = real + "/slambook/ch5/joinMap";
    auto h = rgbd("path: " + q(d) + "\nfx: 518.0\nfy: 519.0\ncx: 325.5\ncy: 253.5");
    std::vector<SampleInfo> s;
    auto frames = read_all(h, &s);
    REQUIRE(frames.size() == 5);
    CHECK(s[0].meta["layout"] == "slambook");
    for (std::size_t i = 0; i < 5; ++i) {
      CHECK(s[i].id == std::to_string(i + 1));
      CHECK(frames[i].has_pose);
      CHECK(frames[i].cloud->width == 640);
      CHECK(frames[i].cloud->height == 480);
    }
    std::ifstream is(d + "/pose.txt");
    double t[7];
    for (double& x : t) is >> x;
    REQUIRE(is);
    const Eigen::Quaterniond want(t[6], t[3], t[4], t[5]);
    CHECK(frames[0].camera_pose.translation().isApprox(Eigen::Vector3d(t[0], t[1], t[2]), 1e-12));
    CHECK(Eigen::Quaterniond(frames[0].camera_pose.linear()).angularDistance(want.normalized()) < 1e-9);
    // Millimetre depth of a room: most valid depths between 0.5 and 5 m.
    std::vector<float> z;
    for (const auto& p : *frames[0].cloud)
      if (std::isfinite(p.z)) z.push_back(p.z);
    CHECK(z.size() > 100000);
    std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
    CHECK(z[z.size() / 2] > 0.5f);
    CHECK(z[z.size() / 2] < 5.0f);
  }
  SUBCASE("TUM frames (slambook ch7, Open3D): depth scale 5000 gives a plausible 0.5-5 m") {
    struct Pair {
      std::string yaml;
      std::size_t n;
    };
    for (const Pair& p :
         {Pair{"path: " + q(real + "/slambook/ch7") + "\nlayout: pairs\nfx: 520.9\nfy: 521.0\ncx: 325.1\ncy: 249.7", 2},
          Pair{"path: " + q(real + "/tum-open3d"), 1},
          Pair{"color: " + q(real + "/slambook/ch7/1.png") + "\ndepth: " + q(real + "/slambook/ch7/1_depth.png"), 1}}) {
      CAPTURE(p.yaml);
      auto h = rgbd(p.yaml + "\ndepth_scale: 5000");
      auto frames = read_all(h);
      REQUIRE(frames.size() == p.n);
      for (const auto& f : frames) {
        CHECK(f.cloud->width == 640);
        std::vector<float> z;
        for (const auto& pt : *f.cloud)
          if (std::isfinite(pt.z)) z.push_back(pt.z);
        REQUIRE(z.size() > 50000);
        std::sort(z.begin(), z.end());
        CHECK(z[z.size() / 20] > 0.3f);  // 5th percentile
        CHECK(z[z.size() / 2] > 0.5f);   // median
        CHECK(z[z.size() / 2] < 5.0f);
        CHECK(z[z.size() * 19 / 20] < 8.0f);  // 95th percentile
      }
    }
  }
}
