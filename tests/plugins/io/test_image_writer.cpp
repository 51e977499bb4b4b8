// io.image_writer: colour, instance, class and depth PNGs of a Frame, decoded here with PCL's
// libpng wrapper (independent of the OpenCV code that wrote them); atomic writes; bad frames.
#include <filesystem>

#include "io_test_util.h"

using namespace iotest;
using homesight::Value;
namespace fs = std::filesystem;

namespace {
constexpr int W = 5, H = 4;

Frame labelled_frame() {
  auto c = pcl::make_shared<Frame::Cloud>(W, H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      auto& p = (*c)[std::size_t(v) * W + u];
      p.r = std::uint8_t(40 * u), p.g = std::uint8_t(50 * v), p.b = 3, p.a = 255;
      p.x = p.y = 0, p.z = 1.0f + 0.25f * float(u);
      if (u == 0 && v == 0) p.z = std::numeric_limits<float>::quiet_NaN();
    }
  Frame f;
  f.cloud = c;
  f.intrinsics.width = W, f.intrinsics.height = H;
  for (int i = 0; i < W * H; ++i) {
    f.instance_labels.push_back(std::uint16_t(i % 3 == 0 ? 0 : 1000 + i));  // > 255: needs 16 bits
    f.class_labels.push_back(std::uint8_t(i % 4));
  }
  return f;
}

SampleInfo sample(const std::string& id) {
  SampleInfo s;
  s.id = id;
  return s;
}
}  // namespace

TEST_CASE("io.image_writer writes colour, instance, class and depth images that decode to the frame") {
  homesight::test::TempDir tmp;
  NodeHarness w(registry(), "io.image_writer", "dir: " + q(tmp.path()) + "\ndepth: true");
  const Frame f = labelled_frame();
  w.sample(sample("v1")).input("frame", Value::make(f));
  w.process();
  CHECK(list_dir(tmp.path()) ==
        std::vector<std::string>{"v1_class.png", "v1_color.png", "v1_depth.png", "v1_instance.png"});
  CHECK(w.node().report()["files_written"] == 4);

  Image8 color = read_png8(tmp / "v1_color.png");
  REQUIRE(color.width == W);
  REQUIRE(color.height == H);
  REQUIRE(color.channels == 3);
  for (int i = 0; i < W * H; ++i) {
    const auto& p = (*f.cloud)[std::size_t(i)];
    CHECK(color.px[3 * i + 0] == p.r);  // PNG stores RGB
    CHECK(color.px[3 * i + 1] == p.g);
    CHECK(color.px[3 * i + 2] == p.b);
  }
  Image16 inst = read_png16(tmp / "v1_instance.png");
  REQUIRE(inst.channels == 1);
  REQUIRE(inst.px.size() == std::size_t(W * H));
  CHECK(inst.px == f.instance_labels);
  Image8 cls = read_png8(tmp / "v1_class.png");
  REQUIRE(cls.channels == 1);
  CHECK(cls.px == f.class_labels);
  Image16 depth = read_png16(tmp / "v1_depth.png");
  REQUIRE(depth.px.size() == std::size_t(W * H));
  CHECK(depth.px[0] == 0);     // NaN: no depth
  CHECK(depth.px[1] == 1250);  // 1.25 m in mm
  CHECK(depth.px[W * H - 1] == 2000);
}

TEST_CASE("io.image_writer: parameters choose the images; frames without labels write colour only") {
  homesight::test::TempDir tmp;
  NodeHarness w(registry(), "io.image_writer", "dir: " + q(tmp.path()) + "\ncolor: false\nclass_labels: false");
  w.sample(sample("a")).input("frame", Value::make(labelled_frame()));
  w.process();
  CHECK(list_dir(tmp.path()) == std::vector<std::string>{"a_instance.png"});

  homesight::test::TempDir tmp2;
  NodeHarness w2(registry(), "io.image_writer", "dir: " + q(tmp2.path()));
  Frame plain = labelled_frame();
  plain.instance_labels.clear();
  plain.class_labels.clear();
  w2.sample(sample("b")).input("frame", Value::make(plain));
  w2.process();
  CHECK(list_dir(tmp2.path()) == std::vector<std::string>{"b_color.png"});
}

TEST_CASE(
    "io.image_writer: an unorganized cloud has no image (skipped, reported); a wrong-size label image is a data "
    "error") {
  homesight::test::TempDir tmp;
  NodeHarness w(registry(), "io.image_writer",
                "dir: " + q(tmp.path()) + "\ninstance_labels: false\nclass_labels: false");
  Frame unorg = labelled_frame();
  auto c = pcl::make_shared<Frame::Cloud>(*unorg.cloud);
  c->width = W * H, c->height = 1;
  unorg.cloud = c;
  w.sample(sample("u")).input("frame", Value::make(unorg));
  w.process();
  CHECK(list_dir(tmp.path()).empty());
  CHECK(w.node().report()["unorganized_skipped"] == 1);
  CHECK(w.node().report()["files_written"] == 0);

  Frame bad = labelled_frame();
  bad.class_labels.pop_back();
  NodeHarness w2(registry(), "io.image_writer", "dir: " + q(tmp.path()));
  w2.sample(sample("l")).input("frame", Value::make(bad));
  Error l = error_of([&] { w2.process(); });
  CHECK(l.category() == ErrorCategory::Data);
  CHECK(l.sample() == "l");
  CHECK(contains(l.message(), "class label image has 19 pixels, not 5x4 = 20"));
  for (const auto& name : list_dir(tmp.path())) CHECK(name.find(".tmp") == std::string::npos);
}
