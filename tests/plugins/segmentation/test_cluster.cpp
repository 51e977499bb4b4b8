// segmentation.cluster (thesis §4.3.5): the same partition as pcl::EuclideanClusterExtraction.
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <random>
#include <set>

#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

namespace {

Segments cluster(const std::vector<Eigen::Vector3f>& pts, const Plane& plane, const std::string& params = "") {
  Segments projected(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) projected[i].centroid = pts[i];
  return run_node("segmentation.cluster", {{"projected", Value::make(projected)}, {"plane", Value::make(plane)}},
                  params)
      .get<Segments>("clusters");
}

std::set<std::vector<int>> as_set(const std::vector<std::vector<int>>& groups) {
  return {groups.begin(), groups.end()};
}

}  // namespace

TEST_CASE("random blobs on the floor plane: the same clusters as PCL") {
  // Loose blobs, and tight ones: projected voxels stack in columns, hundreds per grid cell.
  for (const float sigma : {0.06f, 0.012f}) {
    CAPTURE(sigma);
    const Plane floor = floor_plane(Scene{});
    const Eigen::Vector3f n = floor.coefficients.head<3>();
    const Eigen::Vector3f e1 = Eigen::Vector3f::UnitX(), e2 = n.cross(e1).normalized();
    const Eigen::Vector3f origin = -floor.coefficients[3] * n;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    std::normal_distribution<float> spread(0.f, sigma);
    std::vector<Eigen::Vector3f> pts;
    for (int blob = 0; blob < 12; ++blob) {
      const float a = u(rng), b = u(rng);
      for (int k = 0; k < 150; ++k) pts.push_back(origin + (a + spread(rng)) * e1 + (b + spread(rng)) * e2);
    }
    const Segments ours = cluster(pts, floor);

    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& p : pts) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(cloud);
    std::vector<pcl::PointIndices> found;
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(0.05);
    ec.setMinClusterSize(1);
    ec.setMaxClusterSize(1 << 30);
    ec.setSearchMethod(tree);
    ec.setInputCloud(cloud);
    ec.extract(found);

    std::vector<std::vector<int>> a, b;
    for (const auto& s : ours) a.push_back(s.indices);
    for (const auto& c : found) {
      std::vector<int> g(c.indices.begin(), c.indices.end());
      std::sort(g.begin(), g.end());
      b.push_back(g);
    }
    CHECK(a.size() == b.size());
    CHECK(as_set(a) == as_set(b));
    CHECK(a.size() > 3);
    for (std::size_t k = 1; k < ours.size(); ++k) CHECK(ours[k - 1].indices.size() >= ours[k].indices.size());
  }
}

TEST_CASE("chains link, gaps split: single linkage at the tolerance") {
  const Plane floor = floor_plane(Scene{});
  const Eigen::Vector3f n = floor.coefficients.head<3>();
  const Eigen::Vector3f origin = -floor.coefficients[3] * n, e1 = Eigen::Vector3f::UnitX();
  std::vector<Eigen::Vector3f> pts;
  for (int k = 0; k < 10; ++k) pts.push_back(origin + 0.045f * float(k) * e1);         // one chain
  for (int k = 0; k < 3; ++k) pts.push_back(origin + (1.0f + 0.06f * float(k)) * e1);  // three singles
  const Segments out = cluster(pts, floor);
  REQUIRE(out.size() == 4);
  CHECK(out[0].indices.size() == 10);
  CHECK(cluster(pts, floor, "cluster_tolerance: 0.07").size() == 2);
}

TEST_CASE("no voxels, no clusters") { CHECK(cluster({}, floor_plane(Scene{})).empty()); }
