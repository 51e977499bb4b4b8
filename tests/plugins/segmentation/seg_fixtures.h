#pragma once
// Shared by the segmentation tests: the real scans, a small ray-cast scene with exact ground
// truth (floor, walls, boxes; the simulator's camera: 1.0 m high, pitched 15° down), and
// runners for the chain of nodes and for the composite node.
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "homesight/harness.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/segment.h"
#include "homesight/types/timing.h"
#include "test_support.h"

namespace homesight::segtest {

inline const Registry& registry() { return homesight::test::plugin_registry(); }

// A real scan as a Frame (Kinect intrinsics), or nullopt (with a MESSAGE) when the data is absent.
inline std::optional<Frame> load_real(const std::string& name) {
  const std::string dir = homesight::test::real_data_dir();
  if (dir.empty()) {
    MESSAGE("real data not found; skipping " << name);
    return std::nullopt;
  }
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  if (pcl::io::loadPCDFile(dir + "/pcl/" + name, *cloud) != 0) {
    MESSAGE("cannot read " << name << "; skipping");
    return std::nullopt;
  }
  Frame f;
  f.cloud = cloud;
  f.intrinsics.width = int(cloud->width);
  f.intrinsics.height = int(cloud->height);
  return f;
}

struct Box {
  Eigen::Vector3d lo, hi;  // world: X sideways, Y up (floor at 0), Z ahead of the camera
};

struct Scene {
  double camera_height = 1.0;
  double pitch = 15.0 * M_PI / 180.0;  // down
  bool floor = true;
  std::optional<double> back_wall;  // plane Z = value
  std::optional<double> side_wall;  // plane X = value
  std::vector<Box> boxes;
  int width = 640, height = 480;
  double hole_fraction = 0.0;  // share of pixels in NaN holes (3x3 blocks)
  double noise = 0.0;          // depth noise sigma, m
  unsigned seed = 7;
};

// Camera-frame floor plane of a scene: normal up (towards the camera), d = height.
inline Plane floor_plane(const Scene& s) {
  Plane p;
  p.coefficients = Eigen::Vector4f(0.f, float(-std::cos(s.pitch)), float(-std::sin(s.pitch)), float(s.camera_height));
  p.valid = true;
  return p;
}

inline Frame render(const Scene& s) {
  const Intrinsics k;
  const Eigen::Vector3d ex(1, 0, 0), ey(0, -std::cos(s.pitch), -std::sin(s.pitch)),
      ez(0, -std::sin(s.pitch), std::cos(s.pitch));
  const Eigen::Vector3d origin(0, s.camera_height, 0);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(s.width, s.height);
  cloud->is_dense = false;
  Frame f;
  f.intrinsics.width = s.width, f.intrinsics.height = s.height;
  f.class_labels.assign(std::size_t(s.width) * s.height, std::uint8_t(PixelClass::None));
  f.instance_labels.assign(std::size_t(s.width) * s.height, 0);
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const Eigen::Vector3d dc((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const Eigen::Vector3d dw = dc.x() * ex + dc.y() * ey + dc.z() * ez;
      double best = std::numeric_limits<double>::infinity();
      PixelClass cls = PixelClass::None;
      int inst = 0;
      auto plane_hit = [&](double o, double d, double at, PixelClass c) {
        if (std::fabs(d) < 1e-12) return;
        const double t = (at - o) / d;
        if (t > 0 && t < best) best = t, cls = c, inst = 0;
      };
      if (s.floor) plane_hit(origin.y(), dw.y(), 0.0, PixelClass::Floor);
      if (s.back_wall) plane_hit(origin.z(), dw.z(), *s.back_wall, PixelClass::Wall);
      if (s.side_wall) plane_hit(origin.x(), dw.x(), *s.side_wall, PixelClass::Wall);
      for (std::size_t b = 0; b < s.boxes.size(); ++b) {
        double t0 = 0, t1 = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
          if (std::fabs(dw[a]) < 1e-12) {
            if (origin[a] < s.boxes[b].lo[a] || origin[a] > s.boxes[b].hi[a]) t0 = t1 + 1;
            continue;
          }
          double ta = (s.boxes[b].lo[a] - origin[a]) / dw[a], tb = (s.boxes[b].hi[a] - origin[a]) / dw[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta), t1 = std::min(t1, tb);
        }
        if (t0 <= t1 && t0 > 0 && t0 < best) best = t0, cls = PixelClass::Object, inst = int(b) + 1;
      }
      auto& p = (*cloud)(u, v);
      p.r = p.g = p.b = 128, p.a = 255;
      const std::size_t i = std::size_t(v) * s.width + u;
      if (!std::isfinite(best)) {
        p.x = p.y = p.z = nan;
        continue;
      }
      const double t = best * (1.0 + s.noise * noise(rng));
      p.x = float(t * dc.x()), p.y = float(t * dc.y()), p.z = float(t);
      f.class_labels[i] = std::uint8_t(cls);
      f.instance_labels[i] = std::uint16_t(inst);
    }
  if (s.hole_fraction > 0) {
    std::uniform_int_distribution<int> pu(0, s.width - 3), pv(0, s.height - 3);
    const std::size_t blocks = std::size_t(s.hole_fraction * s.width * s.height / 9.0);
    for (std::size_t b = 0; b < blocks; ++b) {
      const int u0 = pu(rng), v0 = pv(rng);
      for (int dv = 0; dv < 3; ++dv)
        for (int du = 0; du < 3; ++du) {
          auto& p = (*cloud)(u0 + du, v0 + dv);
          p.x = p.y = p.z = nan;
        }
    }
  }
  f.cloud = cloud;
  return f;
}

// Floor, a back wall 2.5 m ahead, and boxes standing on the floor 1.4–2 m ahead.
inline Scene room_scene() {
  Scene s;
  s.back_wall = 2.5;
  s.boxes.push_back({{-0.55, 0.0, 1.5}, {-0.30, 0.30, 1.75}});
  s.boxes.push_back({{0.05, 0.0, 1.6}, {0.25, 0.45, 1.8}});
  s.boxes.push_back({{0.45, 0.0, 1.75}, {0.60, 0.20, 1.9}});
  return s;
}

inline Frame cloud_frame(std::vector<pcl::PointXYZRGBA> pts, int width, int height) {
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  c->points.assign(pts.begin(), pts.end());
  c->width = std::uint32_t(width), c->height = std::uint32_t(height);
  c->is_dense = false;
  Frame f;
  f.cloud = c;
  f.intrinsics.width = width, f.intrinsics.height = height;
  return f;
}

// What one segmenter (the chain or a composite) produced.
struct Outcome {
  Segments kept, rejected;
  Plane plane;
  LabelImage labels;
  std::vector<Timing> timings;
};

// Runs one node through NodeHarness, inputs given as (port, value) pairs.
inline PortValues run_node(const std::string& type, const std::vector<std::pair<std::string, Value>>& inputs,
                           const std::string& params = "") {
  NodeHarness h(registry(), type, params);
  for (const auto& [port, v] : inputs) h.input(port, v);
  return h.process();
}

// The chapter 4 chain, node by node, as pipelines/include/segmentation.yaml wires it.
// `params` maps a node type (without "segmentation.") to its YAML parameters.
struct ChainStages {
  Indices in_range, floor, after_floor, walls, after_walls;
  Normals normals;
  Segments voxels, projected, clusters;
  Outcome out;
};
inline ChainStages run_chain(const Frame& frame, const Plane& calibrated,
                             std::map<std::string, std::string> params = {}) {
  ChainStages st;
  const Value fv = Value::make(frame);
  auto timing = [&](const PortValues& pv) { st.out.timings.push_back(pv.get<Timing>("timing")); };
  auto d = run_node("segmentation.distance_filter", {{"frame", fv}}, params["distance_filter"]);
  timing(d);
  st.in_range = d.get<Indices>("indices");
  auto n = run_node("segmentation.normals", {{"frame", fv}, {"indices", d.get("indices")}}, params["normals"]);
  timing(n);
  st.normals = n.get<Normals>("normals");
  auto fl = run_node(
      "segmentation.floor_removal",
      {{"frame", fv}, {"plane", Value::make(calibrated)}, {"normals", n.get("normals")}, {"indices", d.get("indices")}},
      params["floor_removal"]);
  timing(fl);
  st.floor = fl.get<Indices>("floor");
  st.after_floor = fl.get<Indices>("indices");
  st.out.plane = fl.get<Plane>("plane");
  auto w =
      run_node("segmentation.wall_removal", {{"frame", fv}, {"indices", fl.get("indices")}, {"plane", fl.get("plane")}},
               params["wall_removal"]);
  timing(w);
  st.walls = w.get<Indices>("walls");
  st.after_walls = w.get<Indices>("indices");
  auto vg = run_node("segmentation.voxel_grid", {{"frame", fv}, {"indices", w.get("indices")}}, params["voxel_grid"]);
  timing(vg);
  st.voxels = vg.get<Segments>("voxels");
  auto pr = run_node("segmentation.project_to_floor", {{"voxels", vg.get("voxels")}, {"plane", fl.get("plane")}});
  timing(pr);
  st.projected = pr.get<Segments>("projected");
  auto cl = run_node("segmentation.cluster", {{"projected", pr.get("projected")}, {"plane", fl.get("plane")}},
                     params["cluster"]);
  timing(cl);
  st.clusters = cl.get<Segments>("clusters");
  auto rj = run_node("segmentation.reject",
                     {{"frame", fv},
                      {"voxels", vg.get("voxels")},
                      {"clusters", cl.get("clusters")},
                      {"in_range", d.get("indices")},
                      {"floor", fl.get("floor")},
                      {"walls", w.get("walls")}},
                     params["reject"]);
  timing(rj);
  st.out.kept = rj.get<Segments>("segments");
  st.out.rejected = rj.get<Segments>("rejected");
  st.out.labels = rj.get<LabelImage>("labels");
  return st;
}

// A composite segmenter (segmentation.geometric, .pcl_stock, .pcl_organized).
inline Outcome run_segmenter(const std::string& type, const Frame& frame, const Plane& calibrated,
                             const std::string& params = "") {
  auto pv = run_node(type, {{"frame", Value::make(frame)}, {"plane", Value::make(calibrated)}}, params);
  Outcome o;
  o.kept = pv.get<Segments>("segments");
  o.rejected = pv.get<Segments>("rejected");
  o.plane = pv.get<Plane>("plane");
  o.labels = pv.get<LabelImage>("labels");
  o.timings.push_back(pv.get<Timing>("timing"));
  return o;
}

// The floor plane found in the frame itself (calibrate_floor's auto mode).
inline Plane auto_floor(const Frame& f) {
  auto pv = run_node("segmentation.calibrate_floor", {{"frame", Value::make(f)}}, "mode: auto");
  return pv.get<Plane>("plane");
}

inline std::size_t count_label(const LabelImage& img, std::uint8_t code) {
  std::size_t n = 0;
  for (auto l : img.labels) n += l == code;
  return n;
}

// Share of a ground-truth class's pixels that carry `code`.
inline double recall_of(const Frame& f, const LabelImage& img, PixelClass cls, std::uint8_t code) {
  std::size_t gt = 0, hit = 0;
  for (std::size_t i = 0; i < img.labels.size(); ++i)
    if (f.class_labels[i] == std::uint8_t(cls) && std::isfinite(f.cloud->points[i].z))
      gt++, hit += img.labels[i] == code;
  return gt ? double(hit) / double(gt) : 0.0;
}

// The candidate holding most of the pixels of a rectangle, and how many of them it holds.
inline std::pair<int, std::size_t> candidate_in(const Segments& segs, int width, int x0, int y0, int x1, int y1) {
  int best = -1;
  std::size_t most = 0;
  for (std::size_t s = 0; s < segs.size(); ++s) {
    std::size_t n = 0;
    for (int i : segs[s].indices) {
      const int u = i % width, v = i / width;
      n += u >= x0 && u <= x1 && v >= y0 && v <= y1;
    }
    if (n > most) most = n, best = int(s);
  }
  return {best, most};
}

}  // namespace homesight::segtest
