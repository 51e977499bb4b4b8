// eval.scene_picture: figure 4-5 as PNG, and the label codes as PNG.
#include <fstream>

#include "homesight/harness.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/segment.h"
#include "test_support.h"

using namespace homesight;

namespace {

struct Png {
  int width = 0, height = 0, colour_type = -1;
  std::vector<pcl::RGB> pixels;  // row-major
  const pcl::RGB& at(int x, int y) const { return pixels[std::size_t(y * width + x)]; }
};

// Reads a PNG without an image library in the test: the header by hand, the pixels through the
// io plugin's io.rgbd reader (paired with a flat 16-bit PGM depth image written here).
Png read_png(const std::string& path) {
  Png png;
  const std::string bytes = test::read_file(path);
  REQUIRE(bytes.size() > 33);
  REQUIRE(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  auto be32 = [&](std::size_t at) {
    return int((unsigned char)bytes[at] << 24 | (unsigned char)bytes[at + 1] << 16 | (unsigned char)bytes[at + 2] << 8 |
               (unsigned char)bytes[at + 3]);
  };
  png.width = be32(16), png.height = be32(20), png.colour_type = (unsigned char)bytes[25];
  const std::string depth = path + ".depth.pgm";
  {
    std::ofstream os(depth, std::ios::binary);
    os << "P5\n" << png.width << " " << png.height << "\n65535\n";
    for (int i = 0; i < png.width * png.height; ++i) os.put(char(0x03)).put(char(0xe8));  // 1000 mm
  }
  NodeHarness h(test::plugin_registry(), "io.rgbd", "color: " + path + "\ndepth: " + depth);
  auto& source = dynamic_cast<SourceNode&>(h.node());
  const auto samples = source.enumerate();
  REQUIRE(samples.size() == 1);
  h.sample(samples[0]);
  const Frame f = h.process().get<Frame>("frame");
  for (const auto& p : f.cloud->points) {
    pcl::RGB c;
    c.r = p.r, c.g = p.g, c.b = p.b;
    png.pixels.push_back(c);
  }
  return png;
}

bool is(const pcl::RGB& c, int r, int g, int b) { return c.r == r && c.g == g && c.b == b; }

LabelImage img() {
  LabelImage l;
  l.width = 3, l.height = 2;
  l.labels = {0, 1, 2, 3, 4, 5};
  return l;
}
}  // namespace

TEST_CASE("the interpretation picture: red floor, blue walls, green objects, black rejected, white far") {
  test::TempDir dir("homesight-scene-picture");
  NodeHarness h(test::plugin_registry(), "eval.scene_picture", "dir: " + dir.path());
  SampleInfo s;
  s.id = "frame7";
  h.sample(s);
  h.input("labels", Value::make(img()));
  h.process();
  const Png png = read_png(dir / "frame7.png");
  CHECK(png.width == 3);
  CHECK(png.height == 2);
  CHECK(png.colour_type == 2);         // RGB
  CHECK(is(png.at(1, 0), 255, 0, 0));  // floor: red
  CHECK(is(png.at(2, 0), 0, 0, 255));  // wall: blue
  CHECK(png.at(0, 1).g > 100);         // object: green
  CHECK(png.at(0, 1).r < 100);
  CHECK(is(png.at(1, 1), 0, 0, 0));        // rejected: black
  CHECK(is(png.at(2, 1), 255, 255, 255));  // too far: white
  CHECK(is(png.at(0, 0), 128, 128, 128));  // unmeasured: grey
}

TEST_CASE("one shade of green per kept candidate") {
  test::TempDir dir("homesight-scene-picture-shades");
  LabelImage l;
  l.width = 2, l.height = 1;
  l.labels = {3, 3};
  Segments segs(2);
  segs[0].indices = {0};
  segs[1].indices = {1};
  NodeHarness h(test::plugin_registry(), "eval.scene_picture", "dir: " + dir.path());
  SampleInfo s;
  s.id = "two";
  h.sample(s);
  h.input("labels", Value::make(l)).input("segments", Value::make(segs));
  h.process();
  const Png png = read_png(dir / "two.png");
  const pcl::RGB a = png.at(0, 0), b = png.at(1, 0);
  CHECK((a.r != b.r || a.g != b.g || a.b != b.b));
  CHECK(a.g > 100);
  CHECK(b.g > 100);
}

TEST_CASE("style codes writes the label codes; an empty image writes nothing; a bad one is refused") {
  test::TempDir dir("homesight-scene-codes");
  NodeHarness h(test::plugin_registry(), "eval.scene_picture", "style: codes\ndir: " + dir.path() + "/labels");
  SampleInfo s;
  s.id = "c";
  h.sample(s);
  h.input("labels", Value::make(img()));
  h.process();
  const Png png = read_png(dir / "labels/c.png");
  CHECK(png.colour_type == 0);  // greyscale
  for (int i = 0; i < 6; ++i) CHECK(int(png.pixels[std::size_t(i)].r) == i);

  h.input("labels", Value::make(LabelImage{}));
  h.process();  // nothing to draw, no error
  LabelImage bad;
  bad.width = 5, bad.height = 5;
  bad.labels = {1, 2};
  h.input("labels", Value::make(bad));
  CHECK_THROWS_WITH_AS(h.process(), doctest::Contains("is not 5x5"), Error);
}
