#pragma once
// Thesis §4.3.3, Algorithm 2: wall removal by iterative RANSAC.
#include <vector>

#include "algorithms/plane_fit.h"
#include "algorithms/settings.h"

namespace homesight::seg {

struct WallPlane {
  PlaneCoefficients plane;
  std::size_t points = 0;
  bool wall = false;       // vertical (|normal · floor normal| < max_dot) and nothing seen behind it
  std::size_t behind = 0;  // points seen beyond the plane (estimated from a subsample)
};

// The frame's measured points more than `margin` beyond `plane` on the side away from the camera
// (the origin), estimated from about `sample` pixels of it — all of them, also those past the
// distance filter. The camera is inside the room, so nothing is seen through a true wall; behind
// an object's face there is the wall, or the floor going on. Not in the thesis: Algorithm 2
// removes every large vertical plane, and on the simulated segmentation scenes that took 23% of
// the object pixels (sofa backs, cabinet fronts).
std::size_t points_behind(const CloudView& view, const PlaneCoefficients& plane, double margin,
                          std::size_t sample = 20000);

// Algorithm 2's wall test with the check above: vertical and at most max_behind × inliers behind.
bool is_wall(const CloudView& view, const PlaneCoefficients& plane, std::size_t inliers, const PlaneCoefficients& floor,
             const WallSettings& s, std::size_t* behind = nullptr);

struct WallRemoval {
  PointSet remaining;             // ascending
  std::vector<int> walls;         // ascending
  std::vector<WallPlane> planes;  // every large plane found, in order
};

// Iterative RANSAC on a temporary copy of `points`: each plane of more than min_points inliers
// leaves the temporary cloud, and is removed from the result too when it is vertical (a wall;
// a large horizontal plane — a table — stays for the object stage). Stops when no plane is
// found, the plane is not larger than min_points, or fewer than min_points points remain (the
// thesis' stopping rule, its typo corrected), or after max_planes planes.
WallRemoval remove_walls(const CloudView& view, const PointSet& points, const PlaneCoefficients& floor,
                         const WallSettings& s);

}  // namespace homesight::seg
