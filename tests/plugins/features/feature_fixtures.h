#pragma once
// Small frames, segments and checks shared by the feature tests.
#include <pcl/io/pcd_io.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "homesight/harness.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/histogram.h"
#include "homesight/types/segment.h"
#include "test_support.h"

namespace homesight::test {

struct ColouredPoint {
  float x, y, z;
  int r, g, b;
};

inline Frame make_frame(const std::vector<ColouredPoint>& pts) {
  auto cloud = pcl::make_shared<Frame::Cloud>();
  for (const auto& p : pts) {
    pcl::PointXYZRGBA q;
    q.x = p.x, q.y = p.y, q.z = p.z;
    q.r = static_cast<std::uint8_t>(p.r), q.g = static_cast<std::uint8_t>(p.g), q.b = static_cast<std::uint8_t>(p.b);
    q.a = 255;
    cloud->push_back(q);
  }
  Frame f;
  f.cloud = cloud;
  return f;
}

inline Frame frame_of(const Eigen::Matrix3Xf& points) {
  std::vector<ColouredPoint> pts;
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    pts.push_back({points(0, i), points(1, i), points(2, i), 128, 128, 128});
  return make_frame(pts);
}

inline Normals make_normals(const Eigen::Matrix3Xf& n) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  for (Eigen::Index i = 0; i < n.cols(); ++i) cloud->push_back(pcl::Normal(n(0, i), n(1, i), n(2, i)));
  return Normals{cloud};
}

// One segment holding every point of the frame.
inline Segments whole(const Frame& f) {
  Segment s;
  for (std::size_t i = 0; i < f.cloud->size(); ++i) s.indices.push_back(static_cast<int>(i));
  return {s};
}

inline Histograms run_feature(const std::string& type, const std::string& params, const Frame& f, const Segments& s,
                              const Normals* normals = nullptr, std::size_t sample_index = 0) {
  NodeHarness h(plugin_registry(), type, params);
  SampleInfo info;
  info.index = sample_index;
  info.id = "sample" + std::to_string(sample_index);
  h.sample(info);
  h.input("frame", Value::make(f)).input("segments", Value::make(s));
  if (normals) h.input("normals", Value::make(*normals));
  return h.process().get<Histograms>("histograms");
}

inline double l1_difference(const Histogram& a, const Histogram& b) {
  REQUIRE(a.bins.size() == b.bins.size());
  return (a.bins - b.bins).cwiseAbs().cast<double>().sum();
}

// Finite, non-negative, summing to 1, and shaped as its layout says.
inline void check_normalised(const Histogram& h) {
  long long product = 1;
  for (int n : h.layout) product *= n;
  CHECK(product == h.bins.size());
  CHECK(h.bins.allFinite());
  CHECK(h.bins.minCoeff() >= 0.0f);
  CHECK(h.bins.cast<double>().sum() == doctest::Approx(1.0).epsilon(1e-5));
}

// Points on an ellipsoid (semi-axes a, b, c, centred at `centre`) with outward normals: an
// irregular closed surface whose SPRH is not trivial.
inline void ellipsoid(int n, Eigen::Vector3f axes, Eigen::Vector3f centre, Eigen::Matrix3Xf& p, Eigen::Matrix3Xf& nrm) {
  p.resize(3, n), nrm.resize(3, n);
  for (int i = 0; i < n; ++i) {
    // A Fibonacci sphere: deterministic, nearly uniform.
    const float z = 1.0f - 2.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = static_cast<float>(i) * 2.39996323f;
    const Eigen::Vector3f s(r * std::cos(phi), r * std::sin(phi), z);
    p.col(i) = centre + s.cwiseProduct(axes);
    nrm.col(i) = s.cwiseQuotient(axes).normalized();
  }
}

inline std::string real_pcd(const std::string& name) {
  const std::string dir = real_data_dir();
  return dir.empty() ? std::string() : dir + "/pcl/" + name;
}

inline Frame load_frame(const std::string& path) {
  auto cloud = pcl::make_shared<Frame::Cloud>();
  REQUIRE(pcl::io::loadPCDFile(path, *cloud) == 0);
  Frame f;
  f.cloud = cloud;
  f.intrinsics.width = static_cast<int>(cloud->width);
  f.intrinsics.height = static_cast<int>(cloud->height);
  return f;
}

// "The points in a box": a simple stand-in for segmentation on a real scan — the finite points
// within `half` metres (per axis) of the point nearest the image centre.
inline Segment box_segment(const Frame& f, float half) {
  const auto& c = *f.cloud;
  Eigen::Vector3f centre(0, 0, 0);
  if (f.organized()) {
    // The first finite point in a spiral out of the image centre.
    const int w = static_cast<int>(c.width), h = static_cast<int>(c.height);
    bool found = false;
    for (int r = 0; r < std::max(w, h) && !found; ++r)
      for (int dy = -r; dy <= r && !found; ++dy)
        for (int dx = -r; dx <= r && !found; ++dx) {
          const int x = w / 2 + dx, y = h / 2 + dy;
          if (x < 0 || y < 0 || x >= w || y >= h) continue;
          const auto& p = c(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
          if (std::isfinite(p.z)) centre = p.getVector3fMap(), found = true;
        }
  } else {
    int n = 0;
    for (const auto& p : c)
      if (std::isfinite(p.z)) centre += p.getVector3fMap(), ++n;
    centre /= static_cast<float>(std::max(n, 1));
  }
  Segment s;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = c[i];
    if (!std::isfinite(p.z)) continue;
    if ((p.getVector3fMap() - centre).cwiseAbs().maxCoeff() <= half) s.indices.push_back(static_cast<int>(i));
  }
  return s;
}

}  // namespace homesight::test
