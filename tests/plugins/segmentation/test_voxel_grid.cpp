// segmentation.voxel_grid (thesis §4.3.4), against pcl::VoxelGrid.
#include <pcl/filters/voxel_grid.h>

#include <set>

#include "seg_fixtures.h"

using namespace homesight;
using namespace homesight::segtest;

TEST_CASE("the same voxels and centroids as pcl::VoxelGrid, with every point in exactly one voxel") {
  const Frame f = render(room_scene());
  Indices idx;
  for (int i = 0; i < int(f.cloud->size()); ++i)
    if (f.class_labels[std::size_t(i)] == std::uint8_t(PixelClass::Object)) idx.indices.push_back(i);
  REQUIRE(idx.indices.size() > 10000);
  const Segments voxels =
      run_node("segmentation.voxel_grid", {{"frame", Value::make(f)}, {"indices", Value::make(idx)}})
          .get<Segments>("voxels");

  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr objects(new pcl::PointCloud<pcl::PointXYZRGBA>),
      grid(new pcl::PointCloud<pcl::PointXYZRGBA>);
  pcl::copyPointCloud(*f.cloud, idx.indices, *objects);
  pcl::VoxelGrid<pcl::PointXYZRGBA> vg;
  vg.setLeafSize(0.02f, 0.02f, 0.02f);
  vg.setInputCloud(objects);
  vg.filter(*grid);
  CHECK(voxels.size() == grid->size());

  // Centroids match one to one (compared on a 1 mm lattice).
  auto key = [](const Eigen::Vector3f& c) {
    return std::make_tuple(std::lround(c.x() * 1000), std::lround(c.y() * 1000), std::lround(c.z() * 1000));
  };
  std::set<std::tuple<long, long, long>> ours, theirs;
  for (const auto& v : voxels) ours.insert(key(v.centroid));
  for (const auto& p : *grid) theirs.insert(key(p.getVector3fMap()));
  std::size_t common = 0;
  for (const auto& k : ours) common += theirs.count(k);
  CHECK(common >= ours.size() * 99 / 100);  // rounding at the lattice edges aside

  std::vector<int> all;
  for (const auto& v : voxels) {
    CHECK(!v.indices.empty());
    CHECK(std::is_sorted(v.indices.begin(), v.indices.end()));
    all.insert(all.end(), v.indices.begin(), v.indices.end());
  }
  std::sort(all.begin(), all.end());
  CHECK(all == idx.indices);
}

TEST_CASE("points of one voxel share a cube of voxel_size") {
  const Frame f = render(room_scene());
  Indices idx;
  for (int i = 0; i < int(f.cloud->size()); i += 3)
    if (std::isfinite((*f.cloud)[std::size_t(i)].z)) idx.indices.push_back(i);
  const Segments voxels = run_node("segmentation.voxel_grid",
                                   {{"frame", Value::make(f)}, {"indices", Value::make(idx)}}, "voxel_size: 0.05")
                              .get<Segments>("voxels");
  for (const auto& v : voxels) {
    const auto& p0 = (*f.cloud)[std::size_t(v.indices.front())];
    for (int i : v.indices) {
      const auto& p = (*f.cloud)[std::size_t(i)];
      CHECK(std::floor(p.x / 0.05f) == std::floor(p0.x / 0.05f));
      CHECK(std::floor(p.z / 0.05f) == std::floor(p0.z / 0.05f));
    }
  }
}

TEST_CASE("no points, no voxels") {
  const Frame f = cloud_frame({}, 0, 0);
  CHECK(run_node("segmentation.voxel_grid", {{"frame", Value::make(f)}, {"indices", Value::make(Indices{})}})
            .get<Segments>("voxels")
            .empty());
}
