#include <pcl/features/integral_image_normal.h>
#include <pcl/filters/passthrough.h>
#include <pcl/filters/project_inliers.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <iterator>

#include "algorithms/euclidean_clustering.h"
#include "algorithms/floor_removal.h"
#include "algorithms/label_image.h"
#include "algorithms/pcl_baselines.h"
#include "algorithms/wall_removal.h"

namespace homesight::seg {

using PointT = pcl::PointXYZRGBA;
using CloudT = pcl::PointCloud<PointT>;

namespace {

PlaneCoefficients coefficients_of(const pcl::ModelCoefficients& m) {
  return PlaneCoefficients(m.values[0], m.values[1], m.values[2], m.values[3]);
}

std::vector<int> minus(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

GeometricResult segment_pcl_stock(const Frame& frame, const Plane& calibrated, const GeometricSettings& s) {
  GeometricResult r;
  const CloudView view(frame);
  const CloudT::ConstPtr& cloud = frame.cloud;

  // §4.3.2: PassThrough on z, organized output (out-of-range points become NaN).
  CloudT::Ptr in_range_cloud(new CloudT);
  pcl::Indices in_range;
  {
    pcl::PassThrough<PointT> pass(true);  // removed indices kept: needed (and quiet) for keep-organized
    pass.setInputCloud(cloud);
    pass.setFilterFieldName("z");
    pass.setFilterLimits(0.f, float(s.distance.max_distance));
    pass.filter(in_range);
    pass.setKeepOrganized(true);
    pass.filter(*in_range_cloud);
  }
  r.in_range = in_range.size();

  // §3.3.4: integral-image normals.
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  if (view.organized && !in_range.empty()) {
    pcl::IntegralImageNormalEstimation<PointT, pcl::Normal> ne;
    ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
    ne.setMaxDepthChangeFactor(float(s.normals.depth_change_factor));
    ne.setNormalSmoothingSize(float(s.normals.smoothing));
    ne.setInputCloud(in_range_cloud);
    ne.compute(*normals);
  }

  // Algorithm 1 with SACSegmentation re-estimating the floor.
  FloorSplit split;
  const std::vector<int> in_range_v(in_range.begin(), in_range.end());
  if (calibrated.valid) {
    r.floor_valid = true;
    const PlaneCoefficients pc = calibrated.coefficients;
    const Eigen::Vector3f nf = pc.head<3>();
    PlaneCoefficients floor = pc;
    pcl::IndicesPtr candidates(new pcl::Indices);
    if (!normals->empty())
      for (int i : floor_band(view, in_range_v, pc, s.floor.band)) {
        const Eigen::Vector3f n = (*normals)[std::size_t(i)].getNormalVector3fMap();
        if (n.allFinite() && n.dot(nf) > float(s.floor.normal_dot)) candidates->push_back(i);
      }
    r.floor_support = candidates->size();
    if (candidates->size() > std::size_t(s.floor.min_points)) {
      pcl::SACSegmentation<PointT> seg;
      seg.setOptimizeCoefficients(true);
      seg.setModelType(pcl::SACMODEL_PLANE);
      seg.setMethodType(pcl::SAC_RANSAC);
      seg.setDistanceThreshold(s.floor.band);
      seg.setMaxIterations(s.walls.iterations);
      seg.setInputCloud(cloud);
      seg.setIndices(candidates);
      pcl::PointIndices inl;
      pcl::ModelCoefficients coef;
      seg.segment(inl, coef);
      if (coef.values.size() == 4) {
        floor = orient_like(coefficients_of(coef), nf);
        r.floor_refined = true;
      }
    }
    if (!r.floor_refined) r.warnings.push_back(warn_floor_kept(r.floor_support, s.floor.min_points));
    r.floor_plane = floor;
    split = split_by_floor(view, in_range_v, floor, s.floor);
  } else {
    r.warnings.push_back(warn_no_floor());
    r.floor_plane = usable_plane(calibrated.coefficients);
    split.remaining = in_range_v;
  }
  r.floor_points = split.floor.size();
  r.high_points = split.high.size();

  // Algorithm 2 with SACSegmentation.
  std::vector<int> temp = split.remaining, walls;
  const std::size_t min_points = std::size_t(std::max<long long>(0, s.walls.min_points));
  for (int k = 0; k < s.walls.max_planes && temp.size() >= std::max<std::size_t>(min_points, 3); ++k) {
    pcl::SACSegmentation<PointT> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(s.walls.threshold);
    seg.setMaxIterations(s.walls.iterations);
    seg.setInputCloud(cloud);
    seg.setIndices(pcl::IndicesPtr(new pcl::Indices(temp.begin(), temp.end())));
    pcl::PointIndices inl;
    pcl::ModelCoefficients coef;
    seg.segment(inl, coef);
    if (coef.values.size() != 4 || inl.indices.size() <= min_points) break;
    std::vector<int> in(inl.indices.begin(), inl.indices.end());
    std::sort(in.begin(), in.end());
    temp = minus(temp, in);
    ++r.wall_planes;
    if (is_wall(view, coefficients_of(coef), in.size(), r.floor_plane, s.walls)) {
      ++r.walls;
      std::vector<int> merged;
      std::merge(walls.begin(), walls.end(), in.begin(), in.end(), std::back_inserter(merged));
      walls = std::move(merged);
    }
  }
  const std::vector<int> objects = minus(split.remaining, walls);
  r.wall_points = walls.size();

  // §4.3.4: VoxelGrid; its leaf layout maps each object point to its voxel.
  CloudT::Ptr object_cloud(new CloudT), voxel_cloud(new CloudT);
  pcl::copyPointCloud(*cloud, objects, *object_cloud);
  VoxelSet voxels;
  voxels.offsets.push_back(0);
  if (!objects.empty()) {
    pcl::VoxelGrid<PointT> grid;
    grid.setLeafSize(float(s.voxels.leaf), float(s.voxels.leaf), float(s.voxels.leaf));
    grid.setSaveLeafLayout(true);
    grid.setInputCloud(object_cloud);
    grid.filter(*voxel_cloud);
    std::vector<std::vector<int>> members(voxel_cloud->size());
    for (std::size_t k = 0; k < objects.size(); ++k) {
      const int v = grid.getCentroidIndex((*object_cloud)[k]);
      if (v >= 0) members[std::size_t(v)].push_back(objects[k]);
    }
    for (std::size_t v = 0; v < members.size(); ++v) {
      voxels.members.insert(voxels.members.end(), members[v].begin(), members[v].end());
      voxels.offsets.push_back(int(voxels.members.size()));
      voxels.centroids.push_back((*voxel_cloud)[v].getVector3fMap());
    }
    index_members(voxels, view.size);
  }
  r.voxels = voxels.size();

  // Eq. 4.1: ProjectInliers; §4.3.5: EuclideanClusterExtraction.
  std::vector<std::vector<int>> clusters;
  if (!voxel_cloud->empty()) {
    pcl::ModelCoefficients::Ptr coef(new pcl::ModelCoefficients);
    coef->values = {r.floor_plane[0], r.floor_plane[1], r.floor_plane[2], r.floor_plane[3]};
    CloudT::Ptr projected(new CloudT);
    pcl::ProjectInliers<PointT> proj;
    proj.setModelType(pcl::SACMODEL_PLANE);
    proj.setInputCloud(voxel_cloud);
    proj.setModelCoefficients(coef);
    proj.filter(*projected);
    pcl::search::KdTree<PointT>::Ptr tree(new pcl::search::KdTree<PointT>);
    tree->setInputCloud(projected);
    std::vector<pcl::PointIndices> found;
    pcl::EuclideanClusterExtraction<PointT> ec;
    ec.setClusterTolerance(s.cluster.tolerance);
    ec.setMinClusterSize(1);
    ec.setMaxClusterSize(std::numeric_limits<int>::max());
    ec.setSearchMethod(tree);
    ec.setInputCloud(projected);
    ec.extract(found);
    for (const auto& c : found) {
      std::vector<int> g(c.indices.begin(), c.indices.end());
      std::sort(g.begin(), g.end());
      clusters.push_back(std::move(g));
    }
  }

  // §4.3.6.
  r.candidates = reject_candidates(view, voxels, clusters, s.reject);
  if (!r.candidates.border_checked && !clusters.empty()) r.warnings.push_back(warn_unorganized_border());
  r.labels = make_label_image(view, in_range_v, split.floor, walls, r.candidates.kept, r.candidates.rejected);
  return r;
}

}  // namespace homesight::seg
