// kernels/floor_support: the floor re-estimate's support (Algorithm 1 step 2) equals its scalar
// reference, and the plane it gives is the PCA plane of the agreeing band points.
#include <doctest/doctest.h>

#include <limits>
#include <random>
#include <vector>

#include "kernel_fixtures.h"
#include "kernels/floor_support.h"

using namespace homesight;
using namespace homesight::seg;

namespace {

struct Band {
  std::vector<int> index;
  std::vector<float> nx, ny, nz;
  std::vector<std::uint8_t> ok;
  BandNormals view(std::size_t begin, std::size_t n) const {
    return BandNormals{index.data() + begin, nx.data() + begin, ny.data() + begin,
                       nz.data() + begin,    ok.data() + begin, n};
  }
};

// Normals near the floor's (0, -1, 0) and far from it, some NaN, some not ok.
Band random_band(std::size_t points, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> tilt(-0.6f, 0.6f);
  std::uniform_int_distribution<std::size_t> pick(0, points - 1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Band b;
  for (std::size_t k = 0; k < n; ++k) {
    b.index.push_back(int(pick(rng)));
    float x = tilt(rng), y = -1.f + std::abs(tilt(rng)), z = tilt(rng);
    std::uint8_t ok = rng() % 5 != 0;
    switch (rng() % 8) {
      case 0:
        x = y = z = nan;
        break;
      case 1:
        y = nan;
        break;
      case 2:
        y = 1.f;
        break;  // a ceiling-like normal
      default:
        break;
    }
    b.nx.push_back(x), b.ny.push_back(y), b.nz.push_back(z), b.ok.push_back(ok);
  }
  return b;
}

bool same_plane(const PlaneAccumulator& a, const PlaneAccumulator& b) {
  PlaneCoefficients pa(0, 0, 0, 0), pb(0, 0, 0, 0);
  const bool fa = a.plane(pa), fb = b.plane(pb);
  if (a.count() != b.count() || fa != fb) return false;
  for (int i = 0; i < 4; ++i)
    if (!segtest::same_bits(pa[i], pb[i])) return false;
  return true;
}

}  // namespace

TEST_CASE("add_floor_support equals its scalar reference") {
  const auto points = segtest::kernel_points(3000, 21, 3.f);
  const Band band = random_band(points.size(), 2000, 22);
  const Eigen::Vector3f nf(0.f, -1.f, 0.f);
  for (float min_dot : {0.9f, 0.5f, -1.f})
    for (std::size_t begin : {0, 1, 5})
      for (std::size_t n : {0, 1, 3, 17, 1000}) {
        CAPTURE(min_dot);
        CAPTURE(begin);
        CAPTURE(n);
        PlaneAccumulator kernel, reference;
        add_floor_support(points.data(), band.view(begin, n), nf, min_dot, kernel);
        add_floor_support_reference(points.data(), band.view(begin, n), nf, min_dot, reference);
        CHECK(same_plane(kernel, reference));
      }
}

TEST_CASE("floor_from_support: the PCA plane of the support, else the calibrated plane") {
  const PlaneCoefficients calibrated(0.f, -1.f, 0.f, 1.2f);
  FloorSettings s;
  s.min_points = 10;
  // Every band point on the plane y = 1.25, with the floor's normal.
  std::vector<pcl::PointXYZRGBA> points(50);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  for (auto& p : points) p.x = u(rng), p.y = 1.25f, p.z = 2.f + u(rng);
  std::vector<int> index(points.size());
  for (std::size_t k = 0; k < index.size(); ++k) index[k] = int(k);
  std::vector<float> nx(points.size(), 0.f), ny(points.size(), -1.f), nz(points.size(), 0.f);
  std::vector<std::uint8_t> ok(points.size(), 1);
  PlaneAccumulator acc;
  add_floor_support(points.data(), BandNormals{index.data(), nx.data(), ny.data(), nz.data(), ok.data(), index.size()},
                    calibrated.head<3>(), 0.9f, acc);
  const FloorPlane fp = floor_from_support(acc, points.size(), calibrated, s);
  CHECK(fp.refined);
  CHECK(fp.support == points.size());
  CHECK(fp.plane[1] == doctest::Approx(-1.f));  // oriented like the calibrated plane
  CHECK(fp.plane[3] == doctest::Approx(1.25f));

  // A band of no more than min_points cannot refine, whatever its sums.
  const FloorPlane small = floor_from_support(acc, 10, calibrated, s);
  CHECK_FALSE(small.refined);
  CHECK(small.support == 0);
  CHECK(small.plane == calibrated);
  // An empty support keeps the calibrated plane and says how little it saw.
  const FloorPlane none = floor_from_support(PlaneAccumulator{}, points.size(), calibrated, s);
  CHECK_FALSE(none.refined);
  CHECK(none.plane == calibrated);
}
