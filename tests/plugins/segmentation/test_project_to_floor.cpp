// segmentation.project_to_floor: eq. 4.1.
#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

TEST_CASE("centroids land on the floor plane along its normal; indices are untouched") {
  const Plane floor = floor_plane(Scene{});
  Segments voxels(3);
  voxels[0].centroid = Eigen::Vector3f(0.1f, 0.2f, 1.5f);
  voxels[1].centroid = Eigen::Vector3f(-0.4f, 0.9f, 2.0f);
  voxels[2].centroid = Eigen::Vector3f(0.0f, -0.3f, 1.0f);
  voxels[1].indices = {4, 7};
  const Segments out =
      run_node("segmentation.project_to_floor", {{"voxels", Value::make(voxels)}, {"plane", Value::make(floor)}})
          .get<Segments>("projected");
  REQUIRE(out.size() == 3);
  const Eigen::Vector3f n = floor.coefficients.head<3>();
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(std::fabs(n.dot(out[k].centroid) + floor.coefficients[3]) < 1e-5f);
    const Eigen::Vector3f moved = voxels[k].centroid - out[k].centroid;
    CHECK(moved.cross(n).norm() < 1e-5f);  // along the normal
    CHECK(moved.norm() == doctest::Approx(std::fabs(n.dot(voxels[k].centroid) + floor.coefficients[3])).epsilon(1e-4));
  }
  CHECK(out[1].indices == voxels[1].indices);
}

TEST_CASE("an invalid plane projects onto the camera's horizontal plane") {
  Segments voxels(1);
  voxels[0].centroid = Eigen::Vector3f(0.1f, 0.5f, 1.5f);
  Plane bad;
  bad.coefficients = Eigen::Vector4f(0, 0, 0, 0);
  const Segments out =
      run_node("segmentation.project_to_floor", {{"voxels", Value::make(voxels)}, {"plane", Value::make(bad)}})
          .get<Segments>("projected");
  CHECK(out[0].centroid.y() == doctest::Approx(0.0));
}
