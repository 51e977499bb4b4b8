// Which segment of a training sample shows its object, and its ground truth.
#include "classifier_fixtures.h"
#include "classifier_internals.h"

using namespace homesight;
using namespace homesight::classifiers;

namespace {

Segments three_segments() {
  Segments s(3);
  s[0].indices = {0, 1, 2, 3, 4, 5};  // the largest: the floor, say
  s[1].indices = {6, 7, 8};
  s[2].indices = {9, 10, 11, 12};
  s[1].centroid = Eigen::Vector3f(0.0f, 3.0f, 4.0f);
  return s;
}

}  // namespace

TEST_CASE("the instance image picks the object's segment") {
  Frame f = test::labelled_frame("chair", 1.0, 9.0);
  f.object_id = 4;
  f.instance_labels.assign(13, 0);
  for (int i : {6, 7, 8, 12}) f.instance_labels[static_cast<std::size_t>(i)] = 5;  // id 4 + 1
  const Segments s = three_segments();
  SampleInfo info;
  info.id = "x";
  const auto v = training_view(info, &f, &s, 3, "", "node");
  REQUIRE(v);
  CHECK(v->segment == 1);
  CHECK(v->label == "chair");
  CHECK(v->viewing_angle == 1.0);
  CHECK(v->distance == doctest::Approx(5.0));  // |(0, 3, 4)|, not the frame's 9 m

  // The object in no segment: the sample teaches nothing.
  f.instance_labels.assign(13, 0);
  CHECK_FALSE(training_view(info, &f, &s, 3, "", "node"));
}

TEST_CASE("without an instance image: the largest segment; without segments: the only histogram") {
  const Frame f = test::labelled_frame("lamp", 0.5, 2.0);
  const Segments s = three_segments();
  SampleInfo info;
  info.id = "y";
  CHECK(training_view(info, &f, &s, 3, "", "n")->segment == 0);
  const auto one = training_view(info, &f, nullptr, 1, "", "n");
  REQUIRE(one);
  CHECK(one->segment == 0);
  CHECK(one->distance == 2.0);  // the frame's distance
  CHECK(training_view(info, &f, nullptr, 1, "renamed", "n")->label == "renamed");
  CHECK_THROWS_WITH_AS(training_view(info, &f, nullptr, 2, "", "n"), doctest::Contains("connect the segments port"),
                       Error);
  CHECK_THROWS_WITH_AS(training_view(info, &f, &s, 2, "", "n"), doctest::Contains("2 histograms for 3 segments"),
                       Error);
  // No label anywhere: skipped. A label in the sample metadata (io.dataset) is used.
  CHECK_FALSE(training_view(info, static_cast<const Frame*>(nullptr), nullptr, 1, "", "n"));
  info.meta = {{"object_label", "cup"}, {"viewing_angle", 3.0}, {"distance", 1.5}};
  const auto m = training_view(info, static_cast<const Frame*>(nullptr), nullptr, 1, "", "n");
  REQUIRE(m);
  CHECK(m->label == "cup");
  CHECK(m->viewing_angle == 3.0);
  CHECK(m->distance == 1.5);
  // A frame where segmentation found nothing.
  const Segments none;
  CHECK_FALSE(training_view(info, &f, &none, 0, "", "n"));
}

TEST_CASE("parts of the object's segment are further views of it, cut alike parts share a variant") {
  const Frame f = test::labelled_frame("sofa", 0.5, 2.0);
  Segments s = three_segments();
  s[0].bbox = BoundingBox{0, 0, 9, 3};
  // Parts of the largest segment (the object): its right half (cut by the left border), its left
  // 0.7; one part of segment 2, which is not the object.
  Segment right_half, left_part, other;
  right_half.indices = {3, 4}, right_half.bbox = BoundingBox{5, 0, 9, 3}, right_half.part_of = 0;
  right_half.centroid = Eigen::Vector3f(0.0f, 0.0f, 3.0f);
  left_part.indices = {0, 1, 2}, left_part.bbox = BoundingBox{0, 0, 6, 3}, left_part.part_of = 0;
  other.indices = {9, 10}, other.part_of = 2;
  s.push_back(right_half), s.push_back(left_part), s.push_back(other);
  // Far more points in a part than in any segment would not make it the object.
  s[4].indices.assign(50, 1);
  SampleInfo info;
  info.id = "z";
  const auto views = training_views(info, &f, &s, s.size(), "", "n");
  REQUIRE(views.size() == 3);
  CHECK(views[0].segment == 0);
  CHECK(views[0].variant == 0);
  CHECK(views[1].segment == 3);
  CHECK(views[1].label == "sofa");
  CHECK(views[1].viewing_angle == 0.5);
  CHECK(views[1].distance == doctest::Approx(3.0));  // the part's own centroid
  CHECK(views[2].segment == 4);
  CHECK(views[1].variant != 0);
  CHECK(views[2].variant != 0);
  CHECK(views[1].variant != views[2].variant);  // another border, another fraction
  // The same cut of another view has the same code.
  Segments t = s;
  t[0].bbox = BoundingBox{10, 0, 29, 7};
  t[3].bbox = BoundingBox{20, 0, 29, 7};
  CHECK(training_views(info, &f, &t, t.size(), "", "n")[1].variant == views[1].variant);
  // Only parts: no object segment, nothing taught.
  const Segments parts_only{right_half};
  CHECK(training_views(info, &f, &parts_only, 1, "", "n").empty());
}

TEST_CASE("min_coverage: a view whose segment holds too little of its object teaches nothing") {
  // 13 pixels with depth; the object (id 4) covers 6, 7, 8, 12 and 0; segment 1 holds 6, 7, 8.
  Frame f = test::labelled_frame("chair", 1.0, 9.0);
  f.object_id = 4;
  f.instance_labels.assign(13, 0);
  for (int i : {0, 6, 7, 8, 12}) f.instance_labels[static_cast<std::size_t>(i)] = 5;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(13, 1);
  for (auto& p : cloud->points) p.x = p.y = 0.0f, p.z = 1.0f;
  f.cloud = cloud;
  Segments s = three_segments();
  s[0].indices = {1, 2, 3, 4, 5};  // no object pixel
  SampleInfo info;
  info.id = "c";
  CHECK(object_coverage(f, s[1]) == doctest::Approx(3.0 / 5.0));
  CHECK(training_view(info, &f, &s, 3, "", "n", 0.5));
  CHECK_FALSE(training_view(info, &f, &s, 3, "", "n", 0.7));
  CHECK(training_views(info, &f, &s, 3, "", "n", 0.7).empty());
  // A pixel without depth is not part of what the segment could hold: 3 of 4 measured.
  auto holed = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(*cloud);
  holed->points[0].z = std::numeric_limits<float>::quiet_NaN();
  f.cloud = holed;
  CHECK(object_coverage(f, s[1]) == doctest::Approx(0.75));
  CHECK(training_view(info, &f, &s, 3, "", "n", 0.7));
  // Without an instance image the rule cannot apply: every view counts.
  Frame plain = test::labelled_frame("chair");
  CHECK(object_coverage(plain, s[1]) == 1.0);
}

TEST_CASE("viewing angles round to the nearest of the equally spaced ones") {
  const double deg = 3.14159265358979 / 180;
  CHECK(angle_index(0.0, 6) == 0);
  CHECK(angle_index(59 * deg, 6) == 1);
  CHECK(angle_index(301 * deg, 6) == 5);
  CHECK(angle_index(359 * deg, 6) == 0);
  CHECK(angle_index(-2 * deg, 6) == 0);
  CHECK(angle_index(-61 * deg, 6) == 5);
  CHECK(angle_index(std::nan(""), 6) == -1);
}
