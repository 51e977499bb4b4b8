// Every feature on the real scans in ../shared/data/real/pcl gives finite, normalised histograms.
#include "feature_fixtures.h"

using namespace homesight;
using namespace homesight::test;

namespace {
struct Scan {
  std::string name;
  Frame frame;
  Segments segments;
};

std::vector<Scan> scans() {
  std::vector<Scan> out;
  if (real_data_dir().empty()) return out;
  for (const char* name :
       {"milk_cartoon_all_small_clorox.pcd", "region_growing_rgb_tutorial.pcd", "table_scene_mug_stereo_textured.pcd",
        "frame_20121214T142255.814212.pcd", "milk_color.pcd"}) {
    Scan s;
    s.name = name;
    s.frame = load_frame(real_pcd(name));
    // Segmentation is another node's job: take the points in a box round the image centre (and a
    // smaller one), or the whole cloud for the already-segmented milk carton.
    if (s.frame.organized())
      s.segments = {box_segment(s.frame, 0.15f), box_segment(s.frame, 0.05f)};
    else
      s.segments = whole(s.frame);
    out.push_back(std::move(s));
  }
  return out;
}
}  // namespace

TEST_CASE("features on real scans: finite, non-negative, summing to 1") {
  const auto all = scans();
  if (all.empty()) {
    MESSAGE("skipped: ../shared/data/real is not on this machine");
    return;
  }
  for (const auto& s : all) {
    INFO("scan " << s.name);
    for (const auto& seg : s.segments) CHECK(seg.indices.size() > 100);
    for (const char* type : {"features.sprh", "features.opponent_color", "features.transformed_rgb",
                             "features.hue_saturation", "features.vfh", "features.esf"}) {
      INFO("feature " << type);
      const auto h = run_feature(type, "", s.frame, s.segments);
      REQUIRE(h.size() == s.segments.size());
      for (const auto& x : h) check_normalised(x);
    }
    const auto spread = run_feature("features.sprh", "spreading: linear", s.frame, s.segments);
    for (const auto& x : spread) check_normalised(x);
  }

  // The bag of words, trained on the scans themselves.
  NodeHarness bow(plugin_registry(), "features.sift_bow", "words: 20");
  std::vector<TrainingSample> train;
  for (std::size_t i = 0; i < all.size(); ++i) {
    SampleInfo info;
    info.index = i;
    info.id = all[i].name;
    TrainingSample t = bow.training_sample(info);
    t.inputs.set("frame", Value::make(all[i].frame));
    t.inputs.set("segments", Value::make(all[i].segments));
    train.push_back(std::move(t));
  }
  bow.fit(train);
  for (const auto& s : all) {
    INFO("scan " << s.name);
    bow.input("frame", Value::make(s.frame)).input("segments", Value::make(s.segments));
    const auto h = bow.process().get<Histograms>("histograms");
    REQUIRE(h.size() == s.segments.size());
    for (const auto& x : h) check_normalised(x);
  }
}
