// The real Kinect scans of ../shared/data/real/pcl, the check on real data beside the simulated
// scenes: the objects come out as separate candidates, the floor is labelled. Mounting unknown:
// the `auto` floor.
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

struct Region {
  const char* what;
  int x0, y0, x1, y1;  // a pixel rectangle inside the object (from the scan's colour image)
};

// Every region is mostly held by one candidate (kept or rejected), and no candidate holds two.
void check_separate(const Outcome& o, int width, const std::vector<Region>& regions, bool must_be_kept) {
  std::vector<int> owners;
  for (const auto& r : regions) {
    INFO(std::string(r.what));
    Segments all = o.kept;
    all.insert(all.end(), o.rejected.begin(), o.rejected.end());
    const auto [owner, n] = candidate_in(all, width, r.x0, r.y0, r.x1, r.y1);
    const std::size_t area = std::size_t(r.x1 - r.x0 + 1) * std::size_t(r.y1 - r.y0 + 1);
    CHECK(owner >= 0);
    CHECK(n > area / 2);
    if (must_be_kept) CHECK(owner < int(o.kept.size()));
    for (int other : owners) CHECK(other != owner);
    owners.push_back(owner);
  }
}

double floor_share(const Outcome& o, int width, int x0, int y0, int x1, int y1) {
  std::size_t n = 0, floor = 0;
  for (int v = y0; v <= y1; ++v)
    for (int u = x0; u <= x1; ++u) {
      const auto l = o.labels.labels[std::size_t(v * width + u)];
      if (l == 0) continue;
      ++n;
      floor += l == 1;
    }
  return n ? double(floor) / double(n) : 0.0;
}

}  // namespace

TEST_CASE("milk_cartoon_all_small_clorox: the carton and the bottles are separate candidates") {
  auto f = load_real("milk_cartoon_all_small_clorox.pcd");
  if (!f) return;
  const Plane floor = auto_floor(*f);
  REQUIRE(floor.valid);
  for (const char* type : {"segmentation.geometric", "segmentation.pcl_stock", "segmentation.pcl_organized"}) {
    const Outcome o = run_segmenter(type, *f, floor);
    MESSAGE(std::string(type) << ": " << o.kept.size() << " kept, " << o.rejected.size() << " rejected");
    const bool ours = std::string(type) == "segmentation.geometric";
    // The scan is a close-up (0.6-1 m): 10 cm of border margin is ~70 pixels there and the
    // carton's top is 55 pixels from the image's top edge, and the detergent bottle shows 92
    // voxels (< 100). So Table 4.1's rules reject all three here; they are separate candidates
    // all the same, and all kept with a 5 cm margin and 50 voxels.
    const std::vector<Region> objects = {{"milk carton", 250, 110, 310, 200},
                                         {"detergent bottle", 110, 190, 170, 260},
                                         {"Clorox bottle", 420, 110, 480, 220}};
    if (ours) {
      check_separate(o, 640, objects, false);
      check_separate(run_segmenter(type, *f, floor, "border_margin: 0.05\nmin_voxels: 50"), 640, objects, true);
    }
    CHECK(floor_share(o, 640, 20, 320, 620, 460) > 0.9);   // the carpet in front
    CHECK(floor_share(o, 640, 200, 250, 600, 300) > 0.9);  // between the bottles
  }
}

TEST_CASE("region_growing_rgb_tutorial: the bottle pack, the chair and the cabinet are separate candidates") {
  auto f = load_real("region_growing_rgb_tutorial.pcd");
  if (!f) return;
  const Plane floor = auto_floor(*f);
  REQUIRE(floor.valid);
  const Outcome o = run_segmenter("segmentation.geometric", *f, floor);
  MESSAGE(o.kept.size() << " kept, " << o.rejected.size() << " rejected");
  // The chair and the cabinet reach past the top of the image: the border rule rejects them,
  // but they are candidates of their own. The bottle pack is kept.
  check_separate(
      o, 640, {{"bottle pack", 330, 170, 420, 280}, {"chair", 220, 60, 260, 190}, {"cabinet", 20, 40, 90, 200}}, false);
  const auto [pack, n] = candidate_in(o.kept, 640, 330, 170, 420, 280);
  CHECK(pack >= 0);
  CHECK(n > 1000);
  CHECK(floor_share(o, 640, 20, 320, 620, 460) > 0.9);
  CHECK(floor_share(o, 640, 100, 240, 300, 300) > 0.9);
}
