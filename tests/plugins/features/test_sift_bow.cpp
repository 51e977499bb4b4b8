// features.sift_bow (thesis §5.3.1): vocabulary training, persistence, histograms.
#include <random>
#include <sstream>

#include "feature_fixtures.h"

using namespace homesight;
using namespace homesight::test;

namespace {
// An organized frame with a deterministic texture of random coloured rectangles: SIFT finds
// plenty of corners on it.
Frame textured_frame(unsigned seed, int w = 160, int h = 120) {
  auto cloud = pcl::make_shared<Frame::Cloud>(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1), sz(4, 24), col(0, 255);
  for (auto& p : *cloud) p.r = p.g = p.b = 128;
  for (int k = 0; k < 60; ++k) {
    const int x0 = px(gen), y0 = py(gen), sw = sz(gen), sh = sz(gen);
    const auto r = static_cast<std::uint8_t>(col(gen)), g = static_cast<std::uint8_t>(col(gen)),
               b = static_cast<std::uint8_t>(col(gen));
    for (int y = y0; y < std::min(h, y0 + sh); ++y)
      for (int x = x0; x < std::min(w, x0 + sw); ++x) {
        auto& p = (*cloud)(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
        p.r = r, p.g = g, p.b = b;
      }
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto& p = (*cloud)(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
      p.z = 1.0f, p.x = (static_cast<float>(x) - w / 2.0f) / 525.0f, p.y = (static_cast<float>(y) - h / 2.0f) / 525.0f;
      p.a = 255;
    }
  Frame f;
  f.cloud = cloud;
  return f;
}

// Two segments: the left and the right half of the image.
Segments halves(const Frame& f) {
  const int w = static_cast<int>(f.cloud->width), h = static_cast<int>(f.cloud->height);
  Segments s(2);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) s[x < w / 2 ? 0 : 1].indices.push_back(y * w + x);
  return s;
}

std::string fitted_state(NodeHarness& h, const std::vector<Frame>& frames) {
  std::vector<TrainingSample> samples;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    SampleInfo info;
    info.index = i;
    info.id = "train" + std::to_string(i);
    TrainingSample t = h.training_sample(info);
    t.inputs.set("frame", Value::make(frames[i]));
    t.inputs.set("segments", Value::make(halves(frames[i])));
    samples.push_back(std::move(t));
  }
  h.fit(samples);
  std::ostringstream os;
  h.node().save_state(os);
  return os.str();
}
}  // namespace

TEST_CASE("sift_bow is trainable and refuses to run without a vocabulary") {
  NodeHarness h(plugin_registry(), "features.sift_bow", "words: 10");
  CHECK(h.contract().is_trainable());
  const Frame f = textured_frame(1);
  h.input("frame", Value::make(f)).input("segments", Value::make(halves(f)));
  CHECK_THROWS_WITH_AS(h.process(), doctest::Contains("no vocabulary"), Error);
}

TEST_CASE("vocabulary training is deterministic for a seed, and the seed matters") {
  const std::vector<Frame> train{textured_frame(1), textured_frame(2), textured_frame(3)};
  NodeHarness a(plugin_registry(), "features.sift_bow", "words: 20\nseed: 5");
  NodeHarness b(plugin_registry(), "features.sift_bow", "words: 20\nseed: 5");
  NodeHarness c(plugin_registry(), "features.sift_bow", "words: 20\nseed: 6");
  const std::string sa = fitted_state(a, train), sb = fitted_state(b, train), sc = fitted_state(c, train);
  CHECK(sa.size() == 16 + 20 * 128 * 4);
  CHECK(sa == sb);
  CHECK(sa != sc);
  CHECK(a.node().report()["words"] == 20);
  CHECK(a.node().fit_report()["training_descriptors"].get<int>() >= 20);
}

TEST_CASE("histograms: one per segment, normalised; the state round-trips") {
  const std::vector<Frame> train{textured_frame(1), textured_frame(2)};
  NodeHarness a(plugin_registry(), "features.sift_bow", "words: 16");
  const std::string state = fitted_state(a, train);
  const Frame test = textured_frame(9);
  a.input("frame", Value::make(test)).input("segments", Value::make(halves(test)));
  const auto ha = a.process().get<Histograms>("histograms");
  REQUIRE(ha.size() == 2);
  for (const auto& h : ha) {
    CHECK(h.feature == "sift_bow");
    CHECK(h.layout == std::vector<int>{16});
    check_normalised(h);
    CHECK(h.bins.maxCoeff() < 1.0f);  // several words in use
  }
  NodeHarness b(plugin_registry(), "features.sift_bow", "words: 16");
  std::istringstream is(state);
  b.node().load_state(is);
  b.input("frame", Value::make(test)).input("segments", Value::make(halves(test)));
  const auto hb = b.process().get<Histograms>("histograms");
  CHECK(l1_difference(ha[0], hb[0]) == 0.0);
  CHECK(l1_difference(ha[1], hb[1]) == 0.0);
}

TEST_CASE("bad vocabularies and too little training data are clear errors") {
  NodeHarness h(plugin_registry(), "features.sift_bow", "words: 16");
  std::istringstream junk("not a vocabulary at all");
  CHECK_THROWS_WITH_AS(h.node().load_state(junk), doctest::Contains("bad magic"), Error);
  NodeHarness small(plugin_registry(), "features.sift_bow", "words: 8");
  const std::string state8 = fitted_state(small, {textured_frame(1)});
  std::istringstream is(state8);
  CHECK_THROWS_WITH_AS(h.node().load_state(is), doctest::Contains("8 words"), Error);
  std::istringstream cut(state8.substr(0, 100));
  NodeHarness h8(plugin_registry(), "features.sift_bow", "words: 8");
  CHECK_THROWS_WITH_AS(h8.node().load_state(cut), doctest::Contains("truncated"), Error);
  NodeHarness big(plugin_registry(), "features.sift_bow", "words: 100000");
  CHECK_THROWS_WITH_AS(fitted_state(big, {textured_frame(1)}), doctest::Contains("fewer than the 100000"), Error);
}

TEST_CASE("an unorganized cloud is projected through the intrinsics") {
  const Frame organized = textured_frame(4);
  Frame flat = organized;
  auto cloud = pcl::make_shared<Frame::Cloud>(*organized.cloud);
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  flat.cloud = cloud;
  flat.intrinsics.fx = flat.intrinsics.fy = 525.0;
  flat.intrinsics.cx = 80.0, flat.intrinsics.cy = 60.0;
  flat.intrinsics.width = 160, flat.intrinsics.height = 120;
  NodeHarness h(plugin_registry(), "features.sift_bow", "words: 8");
  fitted_state(h, {textured_frame(1)});
  h.input("frame", Value::make(flat)).input("segments", Value::make(whole(flat)));
  const auto out = h.process().get<Histograms>("histograms");
  check_normalised(out[0]);
  CHECK(out[0].bins.maxCoeff() < 1.0f);
}
