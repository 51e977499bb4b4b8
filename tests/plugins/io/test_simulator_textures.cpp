// Solid textures: the fast integer floor, the vector corner hashes and the four-hash noise for
// z = 0 give exactly the numbers of their plain definitions (simulated frames must not change with the speed-ups).
#include <cmath>
#include <cstring>

#include "algorithms/simulator/rng.h"
#include "algorithms/simulator/textures.h"
#include "test_support.h"

using namespace homesight::io::sim;

TEST_CASE("floor_int equals std::floor") {
  const float edges[] = {0.0f,   -0.0f,      1.0f,        -1.0f,       0.5f,         -0.5f,       1e-7f,
                         -1e-7f, 2.9999998f, -2.9999998f, 16777216.0f, -16777215.0f, 1e6f + 0.5f, -1e6f - 0.5f};
  for (float v : edges) CHECK(floor_int(v) == static_cast<int>(std::floor(v)));
  Rng rng(3);
  for (int i = 0; i < 100000; ++i) {
    const float v = static_cast<float>(rng.uniform(-3000.0, 3000.0));
    REQUIRE(floor_int(v) == static_cast<int>(std::floor(v)));
  }
}

TEST_CASE("value_noise_z0 is value_noise at z = 0, bit for bit") {
  Rng rng(5);
  for (int i = 0; i < 100000; ++i) {
    const float x = static_cast<float>(rng.uniform(-500.0, 500.0)), y = static_cast<float>(rng.uniform(-500.0, 500.0));
    const float a = value_noise(Vec3(x, y, 0.0f), 9u), b = value_noise_z0(x, y, 9u);
    REQUIRE(std::memcmp(&a, &b, sizeof a) == 0);
  }
}

TEST_CASE("value_noise's vector corners give the scalar reference's number, bit for bit") {
  Rng rng(11);
  for (int i = 0; i < 100000; ++i) {
    const Vec3 p(static_cast<float>(rng.uniform(-3000.0, 3000.0)), static_cast<float>(rng.uniform(-3000.0, 3000.0)),
                 static_cast<float>(rng.uniform(-3000.0, 3000.0)));
    const float a = value_noise(p, 23u), b = value_noise_scalar(p, 23u);
    REQUIRE(std::memcmp(&a, &b, sizeof a) == 0);
  }
}

TEST_CASE("value noise lies in [0, 1) and is continuous across lattice cells") {
  Rng rng(7);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(static_cast<float>(rng.uniform(-50.0, 50.0)), static_cast<float>(rng.uniform(-50.0, 50.0)),
                 static_cast<float>(rng.uniform(-50.0, 50.0)));
    const float n = value_noise(p, 17u);
    REQUIRE(n >= 0.0f);
    REQUIRE(n < 1.0f);
  }
  // Either side of a cell face the value is the same to within the slope over the step.
  for (int k = -5; k <= 5; ++k) {
    const float face = static_cast<float>(k);
    const float below = value_noise(Vec3(face - 1e-4f, 0.3f, 0.7f), 17u),
                above = value_noise(Vec3(face, 0.3f, 0.7f), 17u);
    CHECK(std::abs(below - above) < 1e-3f);
  }
}
