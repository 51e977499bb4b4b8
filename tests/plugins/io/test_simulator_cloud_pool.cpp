// The renderer's cloud pool (the pool itself: tests/framework/test_cloud_pool.cpp): a frame
// rendered into a recycled cloud is the frame rendered into a new one.
#include <cstring>

#include "algorithms/simulator/cloud_pool.h"
#include "algorithms/simulator/kinect.h"
#include "algorithms/simulator/scene.h"
#include "test_support.h"

using namespace homesight;
using namespace homesight::io::sim;

TEST_CASE("a frame rendered into a recycled cloud equals one rendered into a fresh cloud") {
  Scene s;
  Material m;
  m.albedo = Vec3(0.6f, 0.3f, 0.2f);
  m.texture = Texture::Noise;
  const int mat = s.add_material(m);
  s.add_primitive(Shape::Box, Vec3(0, 0, 2.05f), Mat3::Identity(), Vec3(6, 6, 0.05f), mat, 1, 2);
  s.add_primitive(Shape::Ellipsoid, Vec3(0.2f, 0.1f, 1.5f), Mat3::Identity(), Vec3(0.3f, 0.2f, 0.2f), mat, 2, 3);
  s.light.lamp_position = Vec3(0, 0, 0);
  s.finalize();
  RenderRequest req;
  req.seed = 42;
  Frame first, second;
  render_frame(s, Eigen::Isometry3d::Identity(), SensorModel{}, req, first);
  // Scribble over an idle cloud and render again: every byte of the new frame is written anew.
  {
    auto c = frame_cloud_pool().acquire();
    c->points.assign(640 * 480, pcl::PointXYZRGBA(1, 2, 3, 4));
  }
  render_frame(s, Eigen::Isometry3d::Identity(), SensorModel{}, req, second);
  REQUIRE(first.cloud->size() == second.cloud->size());
  CHECK(first.cloud->width == second.cloud->width);
  CHECK(first.cloud->height == second.cloud->height);
  CHECK(first.cloud->is_dense == second.cloud->is_dense);
  // The fields a cloud carries (x, y, z, rgba), bit for bit (NaN included); PCL leaves the
  // point's padding bytes unset, and nothing reads or writes them.
  std::size_t differing = 0;
  for (std::size_t i = 0; i < first.cloud->size(); ++i) {
    const auto &a = (*first.cloud)[i], &b = (*second.cloud)[i];
    differing += std::memcmp(a.data, b.data, 3 * sizeof(float)) != 0 || a.rgba != b.rgba;
  }
  CHECK(differing == 0);
}
