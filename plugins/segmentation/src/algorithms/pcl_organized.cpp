#include <pcl/features/integral_image_normal.h>
#include <pcl/filters/passthrough.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>

#include <algorithm>
#include <cmath>

#include "algorithms/flat_hash.h"
#include "algorithms/floor_removal.h"
#include "algorithms/label_image.h"
#include "algorithms/pcl_baselines.h"
#include "algorithms/wall_removal.h"

namespace homesight::seg {

using PointT = pcl::PointXYZRGBA;
using CloudT = pcl::PointCloud<PointT>;

GeometricResult segment_pcl_organized(const Frame& frame, const Plane& calibrated, const GeometricSettings& s) {
  GeometricResult r;
  const CloudView view(frame);
  if (!view.organized && view.size > 0)
    throw data_error("segmentation.pcl_organized needs an organized cloud (this one is " + std::to_string(view.size) +
                     " points in one row)");
  const CloudT::ConstPtr& cloud = frame.cloud;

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
  const std::vector<int> in_range_v(in_range.begin(), in_range.end());
  r.in_range = in_range.size();

  // Planes: OrganizedMultiPlaneSegmentation on integral-image normals (PCL's own thresholds,
  // wall_threshold as the point-to-plane distance).
  std::vector<pcl::PlanarRegion<PointT>, Eigen::aligned_allocator<pcl::PlanarRegion<PointT>>> regions;
  std::vector<pcl::ModelCoefficients> coefficients;
  std::vector<pcl::PointIndices> inliers, label_indices, boundaries;
  pcl::PointCloud<pcl::Label>::Ptr plane_labels(new pcl::PointCloud<pcl::Label>);
  if (view.size >= 9 && !in_range.empty()) {
    pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
    pcl::IntegralImageNormalEstimation<PointT, pcl::Normal> ne;
    ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
    ne.setMaxDepthChangeFactor(float(s.normals.depth_change_factor));
    ne.setNormalSmoothingSize(float(s.normals.smoothing));
    ne.setInputCloud(in_range_cloud);
    ne.compute(*normals);
    pcl::OrganizedMultiPlaneSegmentation<PointT, pcl::Normal, pcl::Label> mps;
    mps.setMinInliers(1000);
    mps.setDistanceThreshold(s.walls.threshold);
    mps.setInputNormals(normals);
    mps.setInputCloud(in_range_cloud);
    mps.segmentAndRefine(regions, coefficients, inliers, plane_labels, label_indices, boundaries);
  }

  // Algorithm 1's choice among the regions: parallel to the calibrated floor and near it.
  FloorSplit split;
  if (calibrated.valid) {
    r.floor_valid = true;
    const PlaneCoefficients pc = calibrated.coefficients;
    PlaneCoefficients floor = pc;
    std::size_t best = 0;
    for (std::size_t k = 0; k < coefficients.size(); ++k) {
      if (coefficients[k].values.size() != 4) continue;
      PlaneCoefficients c(coefficients[k].values[0], coefficients[k].values[1], coefficients[k].values[2],
                          coefficients[k].values[3]);
      c = orient_like(c, pc.head<3>());
      const Eigen::Vector4f centroid = regions[k].getCentroid().homogeneous();
      if (c.head<3>().dot(pc.head<3>()) > float(s.floor.normal_dot) &&
          std::fabs(pc.dot(centroid)) < float(s.floor.band) && inliers[k].indices.size() > best) {
        best = inliers[k].indices.size();
        if (best > std::size_t(s.floor.min_points)) floor = c, r.floor_refined = true;
      }
    }
    r.floor_support = best;
    if (!r.floor_refined) r.warnings.push_back(warn_floor_kept(best, s.floor.min_points));
    r.floor_plane = floor;
    split = split_by_floor(view, in_range_v, floor, s.floor);
  } else {
    r.warnings.push_back(warn_no_floor());
    r.floor_plane = usable_plane(calibrated.coefficients);
    split.remaining = in_range_v;
  }
  r.floor_points = split.floor.size();
  r.high_points = split.high.size();

  // Walls: vertical regions with more than wall_min_points inliers.
  std::vector<std::uint8_t> role(view.size, 0);  // 0 object point, 1 excluded
  std::vector<std::uint8_t> remaining(view.size, 0);
  for (int i : split.remaining) remaining[std::size_t(i)] = 1;
  std::vector<int> walls;
  for (std::size_t k = 0; k < coefficients.size(); ++k) {
    if (coefficients[k].values.size() != 4 ||
        inliers[k].indices.size() <= std::size_t(std::max<long long>(0, s.walls.min_points)))
      continue;
    ++r.wall_planes;
    const PlaneCoefficients plane(coefficients[k].values[0], coefficients[k].values[1], coefficients[k].values[2],
                                  coefficients[k].values[3]);
    if (!is_wall(view, plane, inliers[k].indices.size(), r.floor_plane, s.walls)) continue;
    ++r.walls;
    for (auto i : inliers[k].indices)
      if (remaining[std::size_t(i)]) walls.push_back(int(i)), remaining[std::size_t(i)] = 0;
  }
  std::sort(walls.begin(), walls.end());
  r.wall_points = walls.size();

  // Objects: connected components of the remaining points under a Euclidean comparator.
  pcl::PointCloud<pcl::Label>::Ptr mask(new pcl::PointCloud<pcl::Label>);
  mask->width = cloud->width, mask->height = cloud->height;
  mask->resize(view.size);
  for (std::size_t i = 0; i < view.size; ++i) (*mask)[i].label = remaining[i] ? 0u : 1u;
  std::vector<pcl::PointIndices> components;
  if (view.size >= 4) {
    auto comparator = pcl::make_shared<pcl::EuclideanClusterComparator<PointT, pcl::Label>>();
    comparator->setInputCloud(cloud);
    comparator->setDistanceThreshold(float(s.cluster.tolerance), false);
    comparator->setLabels(mask);
    // The comparator's "exclude" set lists the labels that take part (see its compare()).
    comparator->setExcludeLabels(pcl::make_shared<std::set<std::uint32_t>>(std::set<std::uint32_t>{0u}));
    pcl::PointCloud<pcl::Label> component_labels;
    pcl::OrganizedConnectedComponentSegmentation<PointT, pcl::Label> occ(comparator);
    occ.setInputCloud(cloud);
    occ.segment(component_labels, components);
  }

  // §4.3.6, counting voxels per candidate.
  r.candidates.border_checked = true;
  const float inv = float(1.0 / s.voxels.leaf);
  const ViewBorder frustum(view.intrinsics, view.width, view.height);
  for (const auto& comp : components) {
    Segment seg;
    for (auto i : comp.indices)
      if (remaining[std::size_t(i)]) seg.indices.push_back(int(i));
    if (seg.indices.empty()) continue;
    std::sort(seg.indices.begin(), seg.indices.end());
    FlatIdMap cells(seg.indices.size() / 4 + 16);
    float border = 1e9f;
    for (int i : seg.indices) {
      const auto& p = view.points[std::size_t(i)];
      cells.insert(FlatIdMap::cell_key(std::int64_t(std::floor(p.x * inv)), std::int64_t(std::floor(p.y * inv)),
                                       std::int64_t(std::floor(p.z * inv))));
      border = std::min(border, frustum.distance(p.x, p.y, p.z));
    }
    r.voxels += cells.size();
    describe_segment(view, seg);
    const bool keep = cells.size() >= std::size_t(s.reject.min_voxels) &&
                      cells.size() <= std::size_t(s.reject.max_voxels) && border >= float(s.reject.border_margin);
    (keep ? r.candidates.kept : r.candidates.rejected).push_back(std::move(seg));
    (keep ? r.candidates.kept_voxels : r.candidates.rejected_voxels).push_back(cells.size());
  }
  r.labels = make_label_image(view, in_range_v, split.floor, walls, r.candidates.kept, r.candidates.rejected);
  return r;
}

}  // namespace homesight::seg
