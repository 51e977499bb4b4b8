#pragma once
// Oriented points of a segment, for the shape features.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "algorithms/segment_view.h"
#include "homesight/contract.h"

namespace homesight::features {

// The segment's points that have a finite position and a usable normal. With the frame's
// normals they are read in place (no copy: SPRH touches each only a couple of times); with
// estimated normals they are the estimator's own arrays.
class SurfacePoints {
 public:
  Eigen::Index size() const { return static_cast<Eigen::Index>(index_.size()); }
  Eigen::Vector3f point(Eigen::Index i) const {
    return (*points_)[static_cast<std::size_t>(index_[static_cast<std::size_t>(i)])].getVector3fMap();
  }
  // Unit length (normals that are not are scaled when read).
  Eigen::Vector3f normal(Eigen::Index i) const {
    return unit_normal((*normals_)[static_cast<std::size_t>(index_[static_cast<std::size_t>(i)])]);
  }
  // A normal that takes part (finite and not zero) ...
  static bool usable(const pcl::Normal& n) {
    return std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z) &&
           n.getNormalVector3fMap().squaredNorm() > 0.0f;
  }
  // ... and scaled to unit length when it is not already.
  static Eigen::Vector3f unit_normal(const pcl::Normal& normal) {
    Eigen::Vector3f n = normal.getNormalVector3fMap();
    const float sq = n.squaredNorm();
    if (sq < 0.999f || sq > 1.001f) n /= std::sqrt(sq);
    return n;
  }

 private:
  friend SurfacePoints surface_points(const SegmentView& s, double normal_radius);
  using Points = pcl::PointCloud<pcl::PointXYZRGBA>;
  using NormalCloud = pcl::PointCloud<pcl::Normal>;
  const Points* points_ = nullptr;
  const NormalCloud* normals_ = nullptr;
  std::vector<int> index_;  // into points_ and normals_
  // Estimated normals keep their segment copy here.
  std::shared_ptr<Points> own_points_;
  std::shared_ptr<NormalCloud> own_normals_;
};

// From the frame's normals when the node got them; otherwise estimated on the segment alone by
// PCL's NormalEstimation (PCA of the neighbours within `normal_radius` metres), oriented towards
// the camera at the origin of the frame's cloud.
SurfacePoints surface_points(const SegmentView& s, double normal_radius);

// The `normal_radius` parameter the shape features share.
void declare_normal_radius(Contract& c);

}  // namespace homesight::features
