// kernels/plane_inliers: RANSAC's count, refit sums and split equal their scalar references,
// over random points, NaN and infinite coordinates, empty and one-point inputs, and points all
// on the plane.
#include <doctest/doctest.h>

#include <limits>
#include <random>
#include <vector>

#include "kernel_fixtures.h"
#include "kernels/plane_inliers.h"

using namespace homesight;
using namespace homesight::seg;

namespace {

struct Arrays {
  std::vector<int> index;
  std::vector<float> x, y, z;
  std::size_t size() const { return index.size(); }
};

// The kernel fixtures' points (NaN, ±inf, zero depth), with some put on the plane y = 1.
Arrays random_points(std::size_t n, unsigned seed) {
  const auto points = segtest::kernel_points(n, seed, 3.f);
  std::mt19937 rng(seed + 1);
  Arrays a;
  for (std::size_t k = 0; k < n; ++k) {
    a.index.push_back(int(3 * k + 1));
    a.x.push_back(points[k].x), a.y.push_back(rng() % 3 == 0 ? 1.f : points[k].y), a.z.push_back(points[k].z);
  }
  return a;
}

// Every point on the plane y = 1 (z spread over the Kinect's range).
Arrays on_plane(std::size_t n) {
  Arrays a;
  for (std::size_t k = 0; k < n; ++k)
    a.index.push_back(int(k)), a.x.push_back(0.01f * float(k % 97) - 0.5f), a.y.push_back(1.f),
        a.z.push_back(0.5f + 0.003f * float(k));
  return a;
}

const PlaneF kPlanes[] = {{0.f, 1.f, 0.f, -1.f}, {0.6f, 0.8f, 0.f, -0.7f}, {0.f, 0.f, 1.f, -2.f}};

void check_all(const Arrays& a) {
  for (const PlaneF& pl : kPlanes)
    for (float thr : {0.f, 0.02f, 0.05f, 1.f})
      for (std::size_t begin : {std::size_t(0), std::size_t(1)})
        for (std::size_t n : {0, 1, 2, 7, 64, 1001}) {
          if (begin + n > a.size()) continue;
          CAPTURE(thr);
          CAPTURE(begin);
          CAPTURE(n);
          const float *x = a.x.data() + begin, *y = a.y.data() + begin, *z = a.z.data() + begin;
          const int* index = a.index.data() + begin;
          const std::size_t count = count_inliers(x, y, z, n, pl, thr);
          CHECK(count == count_inliers_reference(x, y, z, n, pl, thr));

          PlaneAccumulator kernel, reference;
          add_inliers(x, y, z, n, pl, thr, kernel);
          add_inliers_reference(x, y, z, n, pl, thr, reference);
          CHECK(kernel.count() == count);
          CHECK(reference.count() == count);
          PlaneCoefficients pk(0, 0, 0, 0), pr(0, 0, 0, 0);
          CHECK(kernel.plane(pk) == reference.plane(pr));
          for (int i = 0; i < 4; ++i) CHECK(segtest::same_bits(pk[i], pr[i]));

          for (bool coordinates : {true, false}) {
            // The kernel's sides with their spare slots; the reference's exactly sized.
            std::vector<int> ki(count + 1), ko(n - count + 1), ri(count), ro(n - count);
            std::vector<float> kx(count + 1), ky(count + 1), kz(count + 1), kox(n - count + 1), koy(n - count + 1),
                koz(n - count + 1), rx(count), ry(count), rz(count), rox(n - count), roy(n - count), roz(n - count);
            const PointArrays kin = coordinates ? PointArrays{ki.data(), kx.data(), ky.data(), kz.data()}
                                                : PointArrays{ki.data(), nullptr, nullptr, nullptr};
            const PointArrays rin = coordinates ? PointArrays{ri.data(), rx.data(), ry.data(), rz.data()}
                                                : PointArrays{ri.data(), nullptr, nullptr, nullptr};
            const std::size_t kn = split_inliers(index, x, y, z, n, pl, thr, kin,
                                                 PointArrays{ko.data(), kox.data(), koy.data(), koz.data()});
            const std::size_t rn = split_inliers_reference(index, x, y, z, n, pl, thr, rin,
                                                           PointArrays{ro.data(), rox.data(), roy.data(), roz.data()});
            CHECK(kn == count);
            CHECK(rn == count);
            ki.resize(count), ko.resize(n - count), kox.resize(n - count), koy.resize(n - count), koz.resize(n - count);
            CHECK(ki == ri);
            CHECK(ko == ro);
            for (std::size_t k = 0; k < n - count; ++k)
              CHECK((segtest::same_bits(kox[k], rox[k]) && segtest::same_bits(koy[k], roy[k]) &&
                     segtest::same_bits(koz[k], roz[k])));
            if (coordinates)
              for (std::size_t k = 0; k < count; ++k)
                CHECK((segtest::same_bits(kx[k], rx[k]) && segtest::same_bits(ky[k], ry[k]) &&
                       segtest::same_bits(kz[k], rz[k])));
          }
        }
}

}  // namespace

TEST_CASE("the plane inlier kernels equal their scalar references on random points") {
  check_all(random_points(1200, 31));
}

TEST_CASE("the plane inlier kernels equal their scalar references when every point is on the plane") {
  const Arrays a = on_plane(1100);
  check_all(a);
  CHECK(count_inliers(a.x.data(), a.y.data(), a.z.data(), a.size(), kPlanes[0], 0.f) == a.size());
}

TEST_CASE("a NaN coordinate is never an inlier, an empty input has none") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float x[] = {nan, 0.f, 0.f}, y[] = {1.f, nan, 1.f}, z[] = {1.f, 1.f, nan};
  CHECK(count_inliers(x, y, z, 3, kPlanes[0], 1.f) == 0);
  CHECK(count_inliers(x, y, z, 0, kPlanes[0], 1.f) == 0);
  CHECK_FALSE(is_inlier(kPlanes[0], nan, 1.f, 1.f, std::numeric_limits<float>::infinity()));
}
