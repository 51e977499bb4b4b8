// IntegralNormals::row_normals (four pixels at a time) equals normal_of, its scalar reference,
// bit for bit, on random window sums with empty and degenerate windows among them.
#include <doctest/doctest.h>

#include <random>

#include "algorithms/integral_normals.h"
#include "kernel_fixtures.h"

using namespace homesight;
using namespace homesight::seg;

TEST_CASE("row_normals equals normal_of") {
  const int W = 203, k = 9;
  std::mt19937 rng(14);
  std::uniform_real_distribution<float> d(-0.2f, 0.2f);
  std::uniform_int_distribution<int> kind(0, 9);
  auto window = [&] {
    NormalWindow w;
    w.h = Float4{d(rng), d(rng), d(rng), float(rng() % 5)};
    w.v = Float4{d(rng), d(rng), d(rng), float(rng() % 5)};
    if (kind(rng) == 0) w.h = Float4{0.f, 0.f, 0.f, 0.f};  // no difference in a window
    if (kind(rng) == 0) w.v = w.h;                         // parallel: no normal
    return w;
  };
  std::vector<NormalWindow> prefix(W + k + 1), carry(W + k);
  for (auto& w : prefix) w = window();
  for (auto& w : carry) w = kind(rng) < 3 ? window() : NormalWindow{};
  const auto points = segtest::kernel_points(std::size_t(W), 15, 3.f);
  const NormalRow row(prefix.data(), carry.data(), k, 0, W);
  std::vector<int> cols;
  for (int u = 0; u < W; ++u)
    if (kind(rng) < 7) cols.push_back(u);
  for (int n : {0, 1, 3, 4, 5, int(cols.size())}) {
    const std::size_t m = std::size_t(n);
    std::vector<float> nx(m), ny(m), nz(m);
    std::vector<std::uint8_t> ok(m);
    IntegralNormals::row_normals(row, points.data(), n, cols.data(), nx.data(), ny.data(), nz.data(), ok.data());
    for (int j = 0; j < n; ++j) {
      float rx, ry, rz;
      bool rok;
      IntegralNormals::normal_of(row.at(cols[std::size_t(j)]), points[std::size_t(cols[std::size_t(j)])], rx, ry, rz,
                                 rok);
      CHECK(bool(ok[std::size_t(j)]) == rok);
      CHECK(segtest::same_bits(nx[std::size_t(j)], rx));
      CHECK(segtest::same_bits(ny[std::size_t(j)], ry));
      CHECK(segtest::same_bits(nz[std::size_t(j)], rz));
    }
  }
}
