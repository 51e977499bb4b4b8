// io.snapshot: one PNG crop per segment, sized to the segment's bounding box plus margin, with
// the outside greyed, transparent or kept; decoded with PCL's libpng wrapper.
#include "homesight/types/segment.h"
#include "io_test_util.h"

using namespace iotest;
using homesight::Segments;
using homesight::Value;

namespace {
constexpr int W = 10, H = 8;

Frame colourful_frame() {
  auto c = pcl::make_shared<Frame::Cloud>(W, H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      auto& p = (*c)[std::size_t(v) * W + u];
      p.r = 200, p.g = std::uint8_t(20 * u), p.b = std::uint8_t(25 * v), p.a = 255;
      p.x = p.y = 0, p.z = 1;
    }
  Frame f;
  f.cloud = c;
  return f;
}
int idx(int u, int v) { return v * W + u; }
SampleInfo sample(const std::string& id) {
  SampleInfo s;
  s.id = id;
  return s;
}
}  // namespace

TEST_CASE("io.snapshot crops each segment's bounding box plus margin and greys the outside") {
  homesight::test::TempDir tmp;
  NodeHarness h(registry(), "io.snapshot", "dir: " + q(tmp.path()) + "\nmargin: 1");
  const Frame f = colourful_frame();
  Segments segs(3);
  segs[0].indices = {idx(3, 2), idx(4, 2), idx(5, 4)};  // box u 3-5, v 2-4 -> with margin u 2-6, v 1-5
  segs[2].indices = {idx(0, 0)};                        // at the corner: the margin is clipped
  h.sample(sample("s")).input("frame", Value::make(f)).input("segments", Value::make(segs));
  h.process();
  CHECK(list_dir(tmp.path()) == std::vector<std::string>{"s_seg0.png", "s_seg2.png"});
  CHECK(h.node().report()["files_written"] == 2);

  Image8 a = read_png8(tmp / "s_seg0.png");
  REQUIRE(a.width == 5);
  REQUIRE(a.height == 5);
  REQUIRE(a.channels == 3);
  auto px = [&](int u, int v, int c) { return a.px[3 * (std::size_t(v) * a.width + u) + c]; };
  // Inside the segment: the original colour (crop pixel (1,1) is image pixel (3,2)).
  CHECK(px(1, 1, 0) == 200);
  CHECK(px(1, 1, 1) == 60);
  CHECK(px(1, 1, 2) == 50);
  // Outside: grey (r = g = b), not the original colour.
  CHECK(px(0, 0, 0) == px(0, 0, 1));
  CHECK(px(0, 0, 1) == px(0, 0, 2));
  CHECK(px(0, 0, 0) != 200);

  Image8 b = read_png8(tmp / "s_seg2.png");
  CHECK(b.width == 2);
  CHECK(b.height == 2);
}

TEST_CASE("io.snapshot transparent background and keep") {
  homesight::test::TempDir tmp;
  const Frame f = colourful_frame();
  Segments segs(1);
  segs[0].indices = {idx(2, 2), idx(3, 3)};
  NodeHarness t(registry(), "io.snapshot", "dir: " + q(tmp / "t") + "\nmargin: 0\nbackground: transparent");
  t.sample(sample("x")).input("frame", Value::make(f)).input("segments", Value::make(segs));
  t.process();
  Image8 a = read_png8(tmp / "t/x_seg0.png");
  REQUIRE(a.channels == 4);
  REQUIRE(a.width == 2);
  CHECK(a.px[3] == 255);          // (0,0) = image (2,2): in the segment, opaque
  CHECK(a.px[4 * 1 + 3] == 0);    // (1,0): outside, transparent
  CHECK(a.px[4 * 3 + 3] == 255);  // (1,1) = image (3,3)

  NodeHarness k(registry(), "io.snapshot", "dir: " + q(tmp / "k") + "\nmargin: 0\nbackground: keep");
  k.sample(sample("x")).input("frame", Value::make(f)).input("segments", Value::make(segs));
  k.process();
  Image8 b = read_png8(tmp / "k/x_seg0.png");
  REQUIRE(b.channels == 3);
  CHECK(b.px[3 * 1 + 1] == 60);  // (1,0) = image (3,2): original green 20*3
}

TEST_CASE("io.snapshot bad input: unorganized frame, index outside the image") {
  homesight::test::TempDir tmp;
  NodeHarness h(registry(), "io.snapshot", "dir: " + q(tmp.path()));
  Segments segs(1);
  segs[0].indices = {5, W * H};
  h.sample(sample("o")).input("frame", Value::make(colourful_frame())).input("segments", Value::make(segs));
  Error e = error_of([&] { h.process(); });
  CHECK(e.category() == ErrorCategory::Data);
  CHECK(e.sample() == "o");
  CHECK(contains(e.message(), "index 80"));

  Frame unorg = colourful_frame();
  auto c = pcl::make_shared<Frame::Cloud>(*unorg.cloud);
  c->width = W * H, c->height = 1;
  unorg.cloud = c;
  segs[0].indices = {1};
  NodeHarness h2(registry(), "io.snapshot", "dir: " + q(tmp.path()));  // h kept the failed inputs
  h2.sample(sample("u")).input("frame", Value::make(unorg)).input("segments", Value::make(segs));
  CHECK(contains(error_of([&] { h2.process(); }).message(), "organized"));
}
