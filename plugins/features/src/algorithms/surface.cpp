#include "algorithms/surface.h"

#include <pcl/common/io.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include <cmath>

namespace homesight::features {

void declare_normal_radius(Contract& c) {
  c.param_float("normal_radius", 0.02,
                "radius of the neighbourhood for normals estimated on the segment when the normals input is not "
                "connected (not fixed by the thesis; 2 cm spans a few Kinect pixels at 1–2 m)")
      .unit("m")
      .min(1e-4);
}

SurfacePoints surface_points(const SegmentView& s, double normal_radius) {
  SurfacePoints out;
  if (s.normals) {
    out.points_ = s.frame.cloud.get();
    out.normals_ = s.normals->normals.get();
    out.index_.reserve(s.points.size());
    for (int i : s.points)
      if (SurfacePoints::usable((*out.normals_)[static_cast<std::size_t>(i)])) out.index_.push_back(i);
    return out;
  }
  if (s.points.size() < 3) return out;
  const auto& cloud = *s.frame.cloud;
  out.own_points_ = pcl::make_shared<SurfacePoints::Points>();
  out.own_points_->reserve(s.points.size());
  for (int i : s.points) out.own_points_->push_back(cloud[static_cast<std::size_t>(i)]);
  auto xyz = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::copyPointCloud(*out.own_points_, *xyz);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(xyz);
  ne.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>(false));
  ne.setRadiusSearch(normal_radius);
  ne.setViewPoint(0.0f, 0.0f, 0.0f);
  out.own_normals_ = pcl::make_shared<SurfacePoints::NormalCloud>();
  ne.compute(*out.own_normals_);
  out.points_ = out.own_points_.get();
  out.normals_ = out.own_normals_.get();
  for (std::size_t i = 0; i < out.own_normals_->size(); ++i)
    if (SurfacePoints::usable((*out.own_normals_)[i])) out.index_.push_back(static_cast<int>(i));
  return out;
}

}  // namespace homesight::features
