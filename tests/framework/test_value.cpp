#include "homesight/value.h"

#include <sstream>

#include "homesight/registry.h"
#include "homesight/types/geometry.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"
#include "homesight/types/segment.h"
#include "test_support.h"

using namespace homesight;

TEST_CASE("Value carries its stable type name and refuses the wrong type") {
  Histogram h;
  h.bins = Eigen::VectorXf::Constant(4, 0.25f);
  h.layout = {4};
  Value v = Value::make(h);
  CHECK(std::string(v.type()) == "Histogram");
  CHECK(v.is<Histogram>());
  CHECK_FALSE(v.is<Scores>());
  CHECK(v.get<Histogram>().bins.size() == 4);
  CHECK_THROWS_AS(v.get<Scores>(), Error);
  Value copy = v;  // copies share the payload
  CHECK(copy.raw() == v.raw());
  CHECK_THROWS_AS(Value().get<Histogram>(), Error);
}

TEST_CASE("shared types round-trip through their binary form and have a JSON form") {
  Registry r;
  Segments segs(2);
  segs[0].indices = {1, 2, 3};
  segs[0].centroid = {0.5f, -0.25f, 2.0f};
  segs[0].bbox = {10, 20, 30, 40};
  segs[1].indices = {7};
  const TypeOps* ops = r.find_type("Segments");
  REQUIRE(ops);
  CHECK(ops->is_list);
  std::stringstream ss;
  ops->write(Value::make(segs), ss);
  Value back = ops->read(ss);
  const auto& b = back.get<Segments>();
  REQUIRE(b.size() == 2);
  CHECK(b[0].indices == segs[0].indices);
  CHECK(b[0].centroid.isApprox(segs[0].centroid));
  CHECK(b[0].bbox.x1 == 30);
  Json j = ops->to_json(back);
  CHECK(j.size() == 2);
  CHECK(j[0]["points"] == 3);
  CHECK(j[0]["bbox"] == Json::array({10, 20, 30, 40}));

  Scores s;
  s.labels = {"chair", "sofa"};
  s.values.resize(2);
  s.values << 0.25f, 0.75f;
  CHECK(r.find_type("Scores")->to_json(Value::make(s)) == Json{{"chair", 0.25}, {"sofa", 0.75}});
  CHECK(s.best() == std::vector<std::string>{"sofa"});
}

TEST_CASE("a truncated binary value is a data error, not garbage") {
  Registry r;
  std::stringstream ss("\x05\x00", std::ios::in | std::ios::binary);
  CHECK_THROWS_AS(r.find_type("Histogram")->read(ss), Error);
}

TEST_CASE("segment indices are stored as runs: compact for row spans, exact in any order") {
  Registry r;
  const TypeOps* ops = r.find_type("Segments");
  REQUIRE(ops);
  Segments segs(2);
  // 100 rows of a 640-wide image, 200 pixels each: 20,000 indices in 100 runs.
  for (int row = 0; row < 100; ++row)
    for (int col = 100; col < 300; ++col) segs[0].indices.push_back(row * 640 + col);
  segs[1].indices = {9, 3, 4, 5, 0, 0, 8, 7, 2147483647};  // unsorted, repeated, the largest int
  std::stringstream ss;
  ops->write(Value::make(segs), ss);
  CHECK(ss.str().size() < 2000);  // raw: 80,000 bytes for the first segment alone
  const Value value = ops->read(ss);
  const auto& back = value.get<Segments>();
  REQUIRE(back.size() == 2);
  CHECK(back[0].indices == segs[0].indices);
  CHECK(back[1].indices == segs[1].indices);
}

TEST_CASE("a segment whose index runs disagree with its count is a data error") {
  Registry r;
  const TypeOps* ops = r.find_type("Segments");
  Segments segs(1);
  segs[0].indices = {4, 5, 6};
  std::stringstream ss;
  ops->write(Value::make(segs), ss);
  std::string bytes = ss.str();
  // Layout: list length (8), index count (8), run vector length (8), then start, length (4 + 4).
  bytes[8] = 2;  // claims 2 indices, the run holds 3
  std::stringstream bad(bytes);
  CHECK_THROWS_AS(ops->read(bad), Error);
}

TEST_CASE("a label image is stored as runs of equal labels and round-trips exactly") {
  Registry r;
  const TypeOps* ops = r.find_type("LabelImage");
  REQUIRE(ops);
  LabelImage l;
  l.width = 640, l.height = 480;
  l.labels.assign(640 * 480, 0);
  for (int row = 100; row < 300; ++row)
    for (int col = 200; col < 400; ++col) l.labels[row * 640 + col] = 3;
  l.labels.back() = 255;
  std::stringstream ss;
  ops->write(Value::make(l), ss);
  CHECK(ss.str().size() < 4000);  // raw: 307,200 bytes
  const Value back = ops->read(ss);
  CHECK(back.get<LabelImage>().labels == l.labels);
  CHECK(back.get<LabelImage>().width == 640);
  std::string bytes = ss.str();
  bytes[8] = 1;  // the pixel count (after width and height) no longer matches the runs
  std::stringstream bad(bytes);
  CHECK_THROWS_AS(ops->read(bad), Error);
}
