// kernels::count_labels: a segment's label counts, against a map counted point by point.
#include "test_support.h"

#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "homesight/kernels/label_counts.h"

using homesight::kernels::count_labels;

TEST_CASE("label counts: ascending labels, the same counts as a map, indices outside counted apart") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    CAPTURE(trial);
    const std::size_t pixels = 1 + rng() % 500;
    std::vector<std::uint16_t> image(pixels);
    // Runs of one label, as a segment's pixels have, with labels recurring in later runs.
    for (std::size_t p = 0; p < pixels;) {
      const std::uint16_t label = std::uint16_t(rng() % 6 == 0 ? 65535 : rng() % 5);
      for (std::size_t run = 1 + rng() % 40; run-- && p < pixels;) image[p++] = label;
    }
    std::vector<int> indices;
    for (std::size_t k = rng() % 300; k--;) indices.push_back(int(rng() % (pixels + 20)) - 10);
    std::map<int, std::size_t> expected;
    std::size_t outside = 0;
    long long first = 0;
    for (int i : indices) {
      if (i < 0 || std::size_t(i) >= pixels) {
        if (outside++ == 0) first = i;
        continue;
      }
      ++expected[image[std::size_t(i)]];
    }
    const auto got = count_labels(image, indices);
    REQUIRE(got.labels.size() == expected.size());
    std::size_t k = 0;
    for (const auto& [label, count] : expected) {
      CHECK(got.labels[k].label == label);
      CHECK(got.labels[k].count == count);
      ++k;
    }
    CHECK(got.outside == outside);
    if (outside) CHECK(got.first_outside == first);
  }
}

TEST_CASE("label counts: unsigned indices, an empty segment, an empty image") {
  const std::vector<std::uint16_t> image = {3, 3, 0, 7};
  const auto a = count_labels(image, std::vector<std::size_t>{0, 1, 3, 9});
  REQUIRE(a.labels.size() == 2);
  CHECK(a.labels[0].label == 3);
  CHECK(a.labels[0].count == 2);
  CHECK(a.labels[1].label == 7);
  CHECK(a.outside == 1);
  CHECK(a.first_outside == 9);
  CHECK(count_labels(image, std::vector<int>{}).labels.empty());
  const auto b = count_labels(std::vector<std::uint16_t>{}, std::vector<int>{-1, 0});
  CHECK(b.labels.empty());
  CHECK(b.outside == 2);
  CHECK(b.first_outside == -1);
}
