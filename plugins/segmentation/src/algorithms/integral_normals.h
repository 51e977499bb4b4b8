#pragma once
// Thesis §3.3.4: integral-image normals by the average 3-D gradient — the normal at a pixel is
// the cross product of the mean vertical and mean horizontal 3-D differences over a
// smoothing × smoothing window, differences being taken between the pixel's neighbours.
//
// Robust to NaN holes: a difference exists only where both neighbours are measured, and each
// window averages the differences that exist (their count travels in a fourth channel), so a
// pixel next to a hole keeps a normal from the valid part of its window. Stock PCL instead
// treats every hole as a depth edge and shrinks the window to the distance from it, which
// leaves the pixels around holes without normals (tests/plugins/segmentation/test_normals.cpp
// compares the two on the real scans). Depth edges (the depth-change factor) are handled by
// dropping the differences that straddle one: |Δz| > 2 · factor · (z + 1) per pixel step, PCL's
// threshold.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "algorithms/cloud_view.h"
#include "algorithms/settings.h"

namespace homesight::seg {

class IntegralNormals {
 public:
  // One estimator per thread, its buffers reused from frame to frame.
  static IntegralNormals& for_this_thread();

  // Builds the window sums over the organized `view`. `usable` (one byte per pixel, or null for
  // "every finite point") marks the points that take part, e.g. those the distance filter kept.
  // Only rows [row_begin, row_end) will be asked for normals (-1: to the last row): the work is
  // done on them and the half window around them, with the same results as on the whole frame
  // (the floor band, where segmentation.geometric needs normals, is a part of the image).
  void prepare(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s, int row_begin = 0,
               int row_end = -1);
  // The unit normal at pixel i, oriented towards the camera; false (and NaN) when it has none or
  // lies outside the rows prepared.
  bool normal(int i, Eigen::Vector3f& n) const;
  bool ready() const { return ready_; }

 private:
  const CloudView* view_ = nullptr;
  std::vector<std::uint8_t> usable_;
  cv::Mat diff_x_, diff_y_;  // CV_32FC4 neighbour differences (Δx, Δy, Δz, 1), 0 where none
  cv::Mat sum_x_, sum_y_;    // their window sums, over rows [row0_, row0_ + rows)
  int row0_ = 0, out_begin_ = 0, out_end_ = 0;  // sums start at row0_; normals in [out_begin_, out_end_)
  bool ready_ = false;
};

}  // namespace homesight::seg
