#pragma once
// Plane estimation shared by floor calibration, floor removal and wall removal: least squares
// (PCA) and RANSAC. A plane is (a, b, c, d) with unit normal (a, b, c): a·x + b·y + c·z + d = 0.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "algorithms/cloud_view.h"
#include "algorithms/point_set.h"
#include "homesight/kernels/simd.h"

namespace homesight::seg {

using PlaneCoefficients = Eigen::Vector4f;

inline float signed_distance(const PlaneCoefficients& pl, const pcl::PointXYZRGBA& p) {
  return pl[0] * p.x + pl[1] * p.y + pl[2] * p.z + pl[3];
}

// Flip the plane so the camera (the origin) lies on its positive side: the normal of a floor
// seen from above then points up, towards the camera.
PlaneCoefficients orient_towards_camera(PlaneCoefficients pl);
// Flip the plane so its normal agrees with `reference` (positive dot product).
PlaneCoefficients orient_like(PlaneCoefficients pl, const Eigen::Vector3f& reference);

// The coefficients of a plane value to compute with: its own when finite with a unit normal,
// else the camera's horizontal plane (0, −1, 0, 0) — projection and clustering need some plane
// even when no floor is known.
PlaneCoefficients usable_plane(const Eigen::Vector4f& coefficients);

// Running sums for a least-squares plane: the plane through the centroid whose normal is the
// covariance's smallest eigenvector (PCA). Double sums: 300k points of a metre or so.
class PlaneAccumulator {
 public:
  void add(float x, float y, float z) { add_if(true, x, y, z); }
  // add(x, y, z) when `take`, else nothing — without a branch (adding zero leaves a sum as it is).
  // The sums run two doubles to a vector (simd.h); each is still the plain running sum in the
  // order the points come.
  void add_if(bool take, float x, float y, float z) {
    const double px = take ? double(x) : 0.0, py = take ? double(y) : 0.0, pz = take ? double(z) : 0.0;
    n_ += take;
    const Double2 xy = {px, py}, xx = {px, px}, zz = {pz, pz}, yz = {py, pz};
    s_xy_ += xy, s_z_ += Double2{pz, 0.0};
    ss_xx_xy_ += xx * xy, ss_xz_yz_ += zz * xy, ss_yy_zz_ += yz * yz;
  }
  std::size_t count() const { return n_; }
  // False when fewer than 3 points or degenerate.
  bool plane(PlaneCoefficients& out) const;

 private:
  using Double2 = kernels::Double2;
  std::size_t n_ = 0;
  Double2 s_xy_ = {0, 0}, s_z_ = {0, 0};                               // Σx Σy, Σz
  Double2 ss_xx_xy_ = {0, 0}, ss_xz_yz_ = {0, 0}, ss_yy_zz_ = {0, 0};  // Σxx Σxy, Σxz Σyz, Σyy Σzz
};

struct RansacSettings {
  double threshold = 0.05;    // m, inlier distance
  int iterations = 200;       // hypotheses at most
  int score_sample = 2000;    // hypotheses are scored on this many random candidates (0 = all)
  double probability = 0.99;  // stop once a better hypothesis is this unlikely
  // A plane with at most this many inliers is reported (found, plane, count) without its inlier
  // and outlier lists: the caller discards it, and the lists are a pass that costs.
  std::size_t min_inliers = 0;
  // False: no lists at all (the caller splits, e.g. with split_by_plane once it knows what the
  // plane is for).
  bool lists = true;
};

struct RansacPlane {
  bool found = false;
  PlaneCoefficients plane = PlaneCoefficients(0, -1, 0, 0);
  std::size_t count = 0;  // inliers
  PointSet inliers;       // a subset of the candidates (empty when count ≤ min_inliers)
  PointSet outliers;      // the other candidates (likewise)
};

// RANSAC plane among `candidates`: hypotheses from three random
// points, scored on a random sample of the candidates; the best is refitted by least squares on
// all its inliers, whose set is then taken again (as PCL's optimised SACSegmentation does).
// The refit sums the inliers without listing them, its inliers are counted, and a last pass
// splits the candidates into inliers and outliers at once (callers iterate on the outliers
// without a set difference) — only for a plane of more than min_inliers.
RansacPlane ransac_plane(const PointSet& candidates, const RansacSettings& s, std::mt19937_64& rng);

// Splits `pts` by their distance to `pl` (at most `threshold`: in), keeping their order;
// `inliers` is how many are in (ransac_plane's count). Without a branch per point: walls and
// objects interleave. The second form keeps only the inliers' indices.
void split_by_plane(const PointSet& pts, const PlaneCoefficients& pl, float threshold, std::size_t inliers,
                    PointSet& in, PointSet& out);
void split_by_plane(const PointSet& pts, const PlaneCoefficients& pl, float threshold, std::size_t inliers,
                    std::vector<int>& in_index, PointSet& out);

}  // namespace homesight::seg
