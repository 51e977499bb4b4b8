// SPRH's batched surflet-pair relation (plugins/features/src/kernels/surflet_pairs.h) against the
// relation written pair by pair with Eigen, as the thesis' equations 3.1–3.8 read: bit for bit,
// on random pairs and on the degenerate ones.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstring>
#include <memory>
#include <random>

#include "kernels/fast_atan2.h"
#include "kernels/surflet_pairs.h"
#include "test_support.h"

using namespace homesight::features;

namespace {

struct Relation {
  float alpha, cos_phi, cos_theta, distance;
};

// The definition, one pair at a time (the implementation SPRH had before the batches).
bool relate_reference(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1, const Eigen::Vector3f& p2,
                      const Eigen::Vector3f& n2, Relation& r) {
  Eigen::Vector3f dp = p2 - p1;
  const float d = dp.norm();
  if (!(d > 0.0f)) return false;
  const float c1 = n1.dot(dp) / d, c2 = n2.dot(dp) / d;
  const bool swap = std::abs(c1) < std::abs(c2);
  const Eigen::Vector3f& u = swap ? n2 : n1;
  const Eigen::Vector3f& nt = swap ? n1 : n2;
  if (swap) dp = -dp;
  Eigen::Vector3f v = dp.cross(u);
  const float vn = v.norm();
  if (!(vn > 1e-12f * d)) return false;
  v /= vn;
  const Eigen::Vector3f w = u.cross(v);
  r.alpha = fast_atan2(w.dot(nt), u.dot(nt));
  r.cos_phi = swap ? -c2 : c1;
  r.cos_theta = v.dot(nt);
  r.distance = d;
  return true;
}

// Room for one batch of relations.
struct RelationArrays {
  static constexpr std::size_t n = SurfletPairBatch::kSize;
  float alpha[n], cos_phi[n], cos_theta[n], distance[n];
  std::int32_t ok[n];
  SurfletRelations view() { return {alpha, cos_phi, cos_theta, distance, ok}; }
};

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void put(SurfletPairBatch& b, std::size_t k, const Eigen::Vector3f& p1, const Eigen::Vector3f& n1,
         const Eigen::Vector3f& p2, const Eigen::Vector3f& n2) {
  b.p1x[k] = p1[0], b.p1y[k] = p1[1], b.p1z[k] = p1[2], b.n1x[k] = n1[0], b.n1y[k] = n1[1], b.n1z[k] = n1[2];
  b.p2x[k] = p2[0], b.p2y[k] = p2[1], b.p2z[k] = p2[2], b.n2x[k] = n2[0], b.n2y[k] = n2[1], b.n2z[k] = n2[2];
}

}  // namespace

TEST_CASE("batched relations equal the pair-by-pair definition bit for bit") {
  std::mt19937 gen(11);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::uniform_real_distribution<float> pos(-1.5f, 1.5f);
  auto batch = std::make_unique<SurfletPairBatch>();
  auto rel = std::make_unique<RelationArrays>();
  std::size_t compared = 0, without = 0;
  for (int round = 0; round < 200; ++round) {
    const std::size_t count =
        round % 7 == 0 ? 1 + std::size_t(round) % SurfletPairBatch::kSize : SurfletPairBatch::kSize;
    std::vector<Eigen::Vector3f> p1(count), n1(count), p2(count), n2(count);
    for (std::size_t k = 0; k < count; ++k) {
      p1[k] = {pos(gen), pos(gen), 1.0f + pos(gen)};
      n1[k] = Eigen::Vector3f(g(gen), g(gen), g(gen)).normalized();
      n2[k] = Eigen::Vector3f(g(gen), g(gen), g(gen)).normalized();
      p2[k] = {pos(gen), pos(gen), 1.0f + pos(gen)};
      switch (k % 16) {  // degenerate pairs among the random ones
        case 3:
          p2[k] = p1[k];
          break;  // coincident points
        case 7:
          p2[k] = p1[k] + 0.3f * n1[k], n2[k] = n1[k];
          break;  // normals along the line
        case 11:
          n2[k] = n1[k];
          break;  // parallel normals
        case 13:
          p2[k] = p1[k] + Eigen::Vector3f(1e-7f, 0.f, 0.f);
          break;  // nearly coincident
        default:
          break;
      }
      put(*batch, k, p1[k], n1[k], p2[k], n2[k]);
    }
    relate_surflet_pairs(*batch, count, rel->view());
    for (std::size_t k = 0; k < count; ++k) {
      Relation r{};
      const bool ok = relate_reference(p1[k], n1[k], p2[k], n2[k], r);
      REQUIRE(bool(rel->ok[k]) == ok);
      if (!ok) {
        ++without;
        continue;
      }
      ++compared;
      CHECK(same_bits(rel->alpha[k], r.alpha));
      CHECK(same_bits(rel->cos_phi[k], r.cos_phi));
      CHECK(same_bits(rel->cos_theta[k], r.cos_theta));
      CHECK(same_bits(rel->distance[k], r.distance));
    }
  }
  MESSAGE(compared << " pairs compared, " << without << " without a relation");
  CHECK(compared > 40000);
  CHECK(without > 1000);
}

TEST_CASE("hand-computed: perpendicular normals across the line") {
  // Two surflets 0.5 m apart along x: with a normal along the line there is no frame (v = 0);
  // with both normals across it, u = n1 = −z, v = x × −z = y, w = u × v = x, so
  // α = atan2(w·n2, u·n2) = 0, cos φ = 0 and cos θ = v·n2 = 1 for n2 = y.
  auto batch = std::make_unique<SurfletPairBatch>();
  auto rel = std::make_unique<RelationArrays>();
  put(*batch, 0, {0, 0, 1}, {1, 0, 0}, {0.5f, 0, 1}, {0, 1, 0});
  relate_surflet_pairs(*batch, 1, rel->view());
  CHECK_FALSE(rel->ok[0]);
  put(*batch, 0, {0, 0, 1}, {0, 0, -1}, {0.5f, 0, 1}, {1, 0, 0});
  relate_surflet_pairs(*batch, 1, rel->view());
  // n2 along the line: the second surflet is the reference, again no frame.
  CHECK_FALSE(rel->ok[0]);
  put(*batch, 0, {0, 0, 1}, {0, 0, -1}, {0.5f, 0, 1}, {0, 1, 0});
  relate_surflet_pairs(*batch, 1, rel->view());
  REQUIRE(rel->ok[0]);
  CHECK(rel->distance[0] == doctest::Approx(0.5));
  CHECK(rel->alpha[0] == doctest::Approx(0.0));
  CHECK(rel->cos_phi[0] == doctest::Approx(0.0));
  CHECK(rel->cos_theta[0] == doctest::Approx(1.0));
}

TEST_CASE("batched pair sampling equals drawing the pairs one call at a time") {
  // The reference: the loop SPRH had before the kernel.
  auto reference = [](Rng& rng, std::uint32_t n, std::size_t count, std::vector<std::uint32_t>& first,
                      std::vector<std::uint32_t>& second) {
    for (std::size_t k = 0; k < count; ++k) {
      first[k] = rng.below(n);
      second[k] = rng.below(n - 1);
      second[k] += second[k] >= first[k];
    }
  };
  for (const std::uint32_t n : {2u, 3u, 17u, 1000u, 123457u, 4000000000u})
    for (const std::size_t count : {std::size_t(1), std::size_t(7), std::size_t(256), std::size_t(10001)}) {
      INFO("n " << n << ", count " << count);
      Rng a = Rng::derive(5, n, count), b = a;
      std::vector<std::uint32_t> f1(count), s1(count), f2(count), s2(count);
      reference(a, n, count, f1, s1);
      sample_surflet_pairs(b, n, count, f2.data(), s2.data());
      CHECK(f1 == f2);
      CHECK(s1 == s2);
      CHECK(a.next() == b.next());  // both streams left at the same place
      for (std::size_t k = 0; k < count; ++k) REQUIRE((f2[k] < n && s2[k] < n && f2[k] != s2[k]));
    }
}
