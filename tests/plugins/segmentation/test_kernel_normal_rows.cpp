// kernels/normal_rows: the vectorised row gathering and masked differences of the integral
// normals equal their scalar references (differences by value: a masked-out one may be −0).
#include <doctest/doctest.h>

#include <random>

#include "kernel_fixtures.h"
#include "kernels/normal_rows.h"

using namespace homesight;
using namespace homesight::seg;

TEST_CASE("gather_row equals its scalar reference") {
  const auto points = segtest::kernel_points(1000, 16, 3.f);
  std::mt19937 rng(17);
  std::vector<std::uint8_t> usable(points.size());
  for (auto& u : usable) u = std::uint8_t(rng() % 4 != 0);
  const std::uint8_t* masks[] = {nullptr, usable.data()};
  for (const std::uint8_t* mask : masks)
    for (std::size_t begin : {0, 1, 3})
      for (std::size_t n : {0, 1, 3, 4, 7, 993}) {
        std::vector<float> g(4 * n, 9.f), r(4 * n, 9.f);
        const std::uint8_t* m = mask ? mask + begin : nullptr;
        gather_row(n, points.data() + begin, m, g.data(), g.data() + n, g.data() + 2 * n, g.data() + 3 * n);
        gather_row_reference(n, points.data() + begin, m, r.data(), r.data() + n, r.data() + 2 * n, r.data() + 3 * n);
        bool same = true;
        for (std::size_t k = 0; k < g.size(); ++k) same = same && segtest::same_bits(g[k], r[k]);
        CHECK(same);
      }
}

TEST_CASE("masked_differences equals its scalar reference") {
  const std::size_t W = 157;
  std::mt19937 rng(18);
  std::uniform_real_distribution<float> xy(-2.f, 2.f), z(0.5f, 4.f);
  std::uniform_int_distribution<int> kind(0, 7);
  // Three gathered rows padded by one point each side: unusable points are 0 with factor 0.
  std::vector<float> rows[3][4];
  for (auto& row : rows) {
    for (auto& a : row) a.assign(W + 2, 0.f);
    for (std::size_t u = 1; u <= W; ++u) {
      if (kind(rng) == 0) continue;  // unusable
      row[0][u] = xy(rng), row[1][u] = xy(rng);
      row[2][u] = kind(rng) == 1 ? z(rng) : 2.f + 0.01f * float(kind(rng));  // depth edges and smooth runs
      row[3][u] = 1.f;
    }
  }
  const GatheredRows g{rows[0][0].data(), rows[0][1].data(), rows[0][2].data(), rows[0][3].data(),
                       rows[1][0].data(), rows[1][1].data(), rows[1][2].data(), rows[1][3].data(),
                       rows[2][0].data(), rows[2][1].data(), rows[2][2].data(), rows[2][3].data()};
  for (float vertical : {0.f, 1.f})
    for (float edge : {0.005f, 0.02f, 1.f}) {
      std::vector<float> o(8 * W, 9.f), r(8 * W, 9.f);
      masked_differences(W, edge, vertical, g, o.data());
      masked_differences_reference(W, edge, vertical, g, r.data());
      std::size_t nonzero = 0, differ = 0;
      for (std::size_t k = 0; k < o.size(); ++k) differ += !(o[k] == r[k]), nonzero += r[k] != 0.f;
      CHECK(differ == 0);
      CHECK(nonzero > 0);
    }
}
