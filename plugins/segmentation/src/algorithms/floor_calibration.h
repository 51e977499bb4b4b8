#pragma once
// Thesis §4.3.1: the floor plane, calibrated once for a mounted camera, and found in the frame
// itself (`auto`) for scans whose mounting is unknown.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "algorithms/plane_fit.h"

namespace homesight::seg {

struct FloorSearch {
  double threshold = 0.05;                         // m, RANSAC inlier distance (§4.3.1)
  int iterations = 500;                            // RANSAC hypotheses per plane
  Eigen::Vector3f up = Eigen::Vector3f(0, -1, 0);  // the camera's up axis (optical frame: −y)
  double max_tilt = 0.785398;                      // rad, how far the floor normal may lean from `up` (45°)
  int max_points = 60000;                          // points used (a regular subsample of the frames)
  std::uint64_t seed = 42;
};

struct FloorFound {
  bool found = false;
  PlaneCoefficients plane = PlaneCoefficients(0, -1, 0, 0);  // normal towards the camera
  std::size_t support = 0;                                   // inliers among the points searched
  std::string reason;                                        // why not, when not found
};

// Calibration (§4.3.1): one RANSAC plane over the calibration frames' points together — frames
// of the bare floor — taking the largest plane whose normal is within max_tilt of `up`.
FloorFound calibrate_floor(const std::vector<const CloudView*>& frames, const FloorSearch& s);

// `auto`: planes are taken out of the frame one by one (largest first, up to six); among those
// whose normal is within max_tilt of `up`, the floor is the lowest along `up` of the ones at least
// a third as large as the largest — a table top beside a bit of visible floor loses to the floor.
FloorFound find_floor_in_frame(const CloudView& frame, const FloorSearch& s);

}  // namespace homesight::seg
