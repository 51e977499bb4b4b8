// The renderer's output, pinned: hashes of a few frames of each preset (small scale), taken from
// the renderer as it was before any speed work. A change meant to make rendering faster must
// leave every byte of every frame as it was (points, colours, instance and class images, pose,
// metadata), so the experiments' results stay the same; these hashes say whether it did.
// A deliberate change to the sensor model or the scenes updates them (and says so in its commit).
#include <cstdint>
#include <cstdio>
#include <string>

#include "algorithms/simulator/presets.h"
#include "test_support.h"

using namespace homesight;
using namespace homesight::io::sim;

namespace {

// FNV-1a, 64 bits.
struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  }
};

// Every byte of the frame the renderer fills, and the sample's metadata.
std::uint64_t frame_hash(const Simulation& sim, std::size_t index) {
  Frame f;
  sim.render(index, f);
  Fnv h;
  REQUIRE(f.cloud);
  const std::uint32_t size[2] = {f.cloud->width, f.cloud->height};
  h.add(size, sizeof size);
  for (const auto& p : f.cloud->points) {
    h.add(&p.x, 3 * sizeof(float));  // bit patterns: NaN where invalid hashes the same every time
    h.add(&p.rgba, sizeof p.rgba);
  }
  h.add(f.instance_labels.data(), f.instance_labels.size() * sizeof(f.instance_labels[0]));
  h.add(f.class_labels.data(), f.class_labels.size() * sizeof(f.class_labels[0]));
  const double intr[4] = {f.intrinsics.fx, f.intrinsics.fy, f.intrinsics.cx, f.intrinsics.cy};
  h.add(intr, sizeof intr);
  h.add(f.camera_pose.matrix().data(), 16 * sizeof(double));
  h.add(&f.timestamp, sizeof f.timestamp);
  h.add(&f.object_id, sizeof f.object_id);
  h.add(f.object_label.data(), f.object_label.size());
  h.add(&f.viewing_angle, sizeof f.viewing_angle);
  h.add(&f.distance, sizeof f.distance);
  const std::string meta = sim.meta(sim.plan(index)).dump();
  h.add(meta.data(), meta.size());
  return h.h;
}

struct Expected {
  std::size_t index;
  std::uint64_t hash;
};

void check(const std::string& preset, std::initializer_list<Expected> frames) {
  SimConfig c;
  c.preset = preset;
  c.seed = 1;
  const Simulation sim(c);
  for (const Expected& e : frames) {
    const std::uint64_t got = frame_hash(sim, e.index);
    char text[64];
    std::snprintf(text, sizeof text, "%s #%zu: 0x%016llxULL", preset.c_str(), e.index,
                  static_cast<unsigned long long>(got));
    INFO(text);
    CHECK(got == e.hash);
  }
}

}  // namespace

TEST_CASE("offline frames render byte for byte as before") {
  check("offline", {{0, 0x7d2ad1f0b1c9fa4aULL}, {37, 0xe0436cd008be309cULL}, {359, 0xd3c67d552092ed41ULL}});
}

TEST_CASE("online frames render byte for byte as before (motion blur included)") {
  check("online", {{0, 0x9344a3d8d3ab8d6aULL}, {17, 0xa8f61fa57d24f468ULL}, {39, 0xf472f4a159a01855ULL}});
}

TEST_CASE("segmentation frames render byte for byte as before") {
  check("segmentation", {{0, 0xa9202f10453be394ULL}, {5, 0xa570aed5632cddd7ULL}, {9, 0xe30ea23a6f90e4c2ULL}});
}
