#include "algorithms/integral_normals.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace homesight::seg {

IntegralNormals& IntegralNormals::for_this_thread() {
  thread_local IntegralNormals n;
  return n;
}

void IntegralNormals::prepare(const CloudView& view, const std::uint8_t* usable, const NormalSettings& s, int row_begin,
                              int row_end) {
  view_ = &view;
  ready_ = false;
  if (!view.organized || view.width < 3 || view.height < 3) return;
  const int W = view.width, H = view.height;
  const int k = std::max(1, int(s.smoothing));
  out_begin_ = std::clamp(row_begin, 0, H);
  out_end_ = row_end < 0 ? H : std::clamp(row_end, out_begin_, H);
  if (out_begin_ == out_end_) return;
  // The rows the windows of the output rows reach; differences there read one row further.
  const int lo = std::max(0, out_begin_ - (k / 2 + 1)), hi = std::min(H, out_end_ + k / 2 + 1);
  const int ulo = std::max(0, lo - 1), uhi = std::min(H, hi + 1);
  usable_.resize(view.size);  // buffers are reused between frames: no page faults for fresh 20 MB
  for (std::size_t i = std::size_t(ulo) * W, end = std::size_t(uhi) * W; i < end; ++i)
    usable_[i] = (usable ? usable[i] != 0 : true) && view.valid(i);

  // Differences between the neighbours of each pixel, with a count channel: (dx, dy, dz, 1).
  diff_x_.create(H, W, CV_32FC4);
  diff_y_.create(H, W, CV_32FC4);
  cv::Mat diff_x = diff_x_.rowRange(lo, hi);
  cv::Mat diff_y = diff_y_.rowRange(lo, hi);
  diff_x.setTo(cv::Scalar::all(0));
  diff_y.setTo(cv::Scalar::all(0));
  const float factor = float(s.depth_change_factor);
  auto continuous = [factor](float za, float zb) { return std::fabs(za - zb) <= 2.f * factor * (std::fabs(za) + 1.f) * 2.f; };
  const pcl::PointXYZRGBA* P = view.points;
  const std::uint8_t* U = usable_.data();
  for (int v = lo; v < hi; ++v) {
    cv::Vec4f* dx = diff_x.ptr<cv::Vec4f>(v - lo);
    cv::Vec4f* dy = diff_y.ptr<cv::Vec4f>(v - lo);
    const std::size_t row = std::size_t(v) * W;
    for (int u = 1; u + 1 < W; ++u) {
      const std::size_t l = row + u - 1, r = row + u + 1;
      if (U[l] && U[r] && continuous(P[l].z, P[r].z))
        dx[u] = cv::Vec4f(P[r].x - P[l].x, P[r].y - P[l].y, P[r].z - P[l].z, 1.f);
    }
    if (v == 0 || v + 1 == H) continue;
    for (int u = 0; u < W; ++u) {
      const std::size_t a = row - W + u, b = row + W + u;
      if (U[a] && U[b] && continuous(P[a].z, P[b].z))
        dy[u] = cv::Vec4f(P[b].x - P[a].x, P[b].y - P[a].y, P[b].z - P[a].z, 1.f);
    }
  }
  // Window sums (not means: only the direction of the cross product matters). Zero padding
  // outside the image: the count channel makes border windows average what they hold. Rows
  // beyond [lo, hi) are never reached by an output row's window (BORDER_ISOLATED: not read).
  cv::boxFilter(diff_x, sum_x_, -1, cv::Size(k, k), cv::Point(-1, -1), false, cv::BORDER_CONSTANT | cv::BORDER_ISOLATED);
  cv::boxFilter(diff_y, sum_y_, -1, cv::Size(k, k), cv::Point(-1, -1), false, cv::BORDER_CONSTANT | cv::BORDER_ISOLATED);
  row0_ = lo;
  ready_ = true;
}

bool IntegralNormals::normal(int i, Eigen::Vector3f& n) const {
  n.setConstant(std::numeric_limits<float>::quiet_NaN());
  if (!ready_) return false;
  const int W = view_->width, v = i / W;
  if (v < out_begin_ || v >= out_end_ || !usable_[std::size_t(i)]) return false;
  const cv::Vec4f& gx = sum_x_.ptr<cv::Vec4f>(v - row0_)[i % W];
  const cv::Vec4f& gy = sum_y_.ptr<cv::Vec4f>(v - row0_)[i % W];
  if (gx[3] < 0.5f || gy[3] < 0.5f) return false;
  const Eigen::Vector3f a(gy[0], gy[1], gy[2]), b(gx[0], gx[1], gx[2]);
  Eigen::Vector3f c = a.cross(b);
  const float len = c.norm();
  if (!(len > 0.f) || !std::isfinite(len)) return false;
  c /= len;
  const auto& p = view_->points[i];
  if (c[0] * p.x + c[1] * p.y + c[2] * p.z > 0.f) c = -c;  // towards the viewpoint (the origin)
  n = c;
  return true;
}

}  // namespace homesight::seg
