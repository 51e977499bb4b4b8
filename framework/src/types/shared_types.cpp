// JSON (for taps) and binary (for the cache) forms of the shared data types.
#include "shared_types.h"

#include <cmath>
#include <limits>
#include <map>

#include "homesight/serialize.h"
#include "homesight/types/detection.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/histogram.h"
#include "homesight/types/scores.h"
#include "homesight/types/segment.h"
#include "homesight/types/semantic_map.h"
#include "homesight/types/view_truth.h"

namespace homesight {

namespace {

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

template <class V>
Json vec_json(const V& v) {
  Json a = Json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(number_or_null(v[i]));
  return a;
}

void write_vecf(std::ostream& os, const Eigen::VectorXf& v) {
  std::vector<float> tmp(v.data(), v.data() + v.size());
  bin::write_vector(os, tmp);
}
Eigen::VectorXf read_vecf(std::istream& is) {
  auto tmp = bin::read_vector<float>(is);
  return Eigen::Map<const Eigen::VectorXf>(tmp.data(), static_cast<Eigen::Index>(tmp.size()));
}
void write_strings(std::ostream& os, const std::vector<std::string>& v) {
  bin::write<std::uint64_t>(os, v.size());
  for (const auto& s : v) bin::write_string(os, s);
}
std::vector<std::string> read_strings(std::istream& is) {
  auto n = bin::read<std::uint64_t>(is);
  if (n > bin::kMaxElements) throw data_error("corrupt binary data: list length");
  std::vector<std::string> v;
  for (std::uint64_t i = 0; i < n; ++i) v.push_back(bin::read_string(is));
  return v;
}

template <class T, class W>
void write_list(std::ostream& os, const std::vector<T>& v, W&& w) {
  bin::write<std::uint64_t>(os, v.size());
  for (const auto& x : v) w(x, os);
}
template <class T, class R>
std::vector<T> read_list(std::istream& is, R&& r) {
  auto n = bin::read<std::uint64_t>(is);
  if (n > bin::kMaxElements) throw data_error("corrupt binary data: list length");
  std::vector<T> v;
  v.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) v.push_back(r(is));
  return v;
}

// --- Histogram
void write_hist(const Histogram& h, std::ostream& os) {
  write_vecf(os, h.bins);
  bin::write_vector(os, h.layout);
  bin::write_string(os, h.feature);
}
Histogram read_hist(std::istream& is) {
  Histogram h;
  h.bins = read_vecf(is);
  h.layout = bin::read_vector<int>(is);
  h.feature = bin::read_string(is);
  return h;
}

// --- Scores
void write_scores(const Scores& s, std::ostream& os) {
  write_strings(os, s.labels);
  write_vecf(os, s.values);
  bin::write(os, s.confidence);
}
Scores read_scores(std::istream& is) {
  Scores s;
  s.labels = read_strings(is);
  s.values = read_vecf(is);
  s.confidence = bin::read<float>(is);
  return s;
}

// --- Segment
// Indices as runs of consecutive values (start, length): a candidate is a few hundred row spans
// of the image, so the cache holds ~2 % of the raw list; any order round-trips exactly.
void write_indices(std::ostream& os, const std::vector<int>& indices) {
  std::vector<std::int32_t> runs;  // start, length, start, length, ...
  for (const int i : indices) {
    if (!runs.empty() && std::int64_t(runs[runs.size() - 2]) + runs.back() == i)
      ++runs.back();
    else
      runs.insert(runs.end(), {i, 1});
  }
  bin::write<std::uint64_t>(os, indices.size());
  bin::write_vector(os, runs);
}
std::vector<int> read_indices(std::istream& is) {
  const auto n = bin::read<std::uint64_t>(is);
  const auto runs = bin::read_vector<std::int32_t>(is);
  if (n > bin::kMaxElements || runs.size() % 2 != 0) throw data_error("corrupt binary data: segment indices");
  std::vector<int> indices;
  indices.reserve(n);
  for (std::size_t r = 0; r < runs.size(); r += 2) {
    if (runs[r] < 0 || runs[r + 1] <= 0 || runs[r + 1] > static_cast<std::int64_t>(n - indices.size()) ||
        runs[r] > std::numeric_limits<std::int32_t>::max() - (runs[r + 1] - 1))
      throw data_error("corrupt binary data: segment index run");
    for (std::int32_t k = 0; k < runs[r + 1]; ++k) indices.push_back(runs[r] + k);
  }
  if (indices.size() != n) throw data_error("corrupt binary data: segment index count");
  return indices;
}

// Labels as runs of equal values, each a label byte and its length as a base-128 varint: a label
// image is spans of floor, wall, candidate and dropout, most of them short (~6 % of the raw
// 307,200 bytes of a Kinect frame).
void write_label_runs(std::ostream& os, const std::vector<std::uint8_t>& labels) {
  std::vector<std::uint8_t> runs;
  for (std::size_t i = 0; i < labels.size();) {
    std::size_t j = i + 1;
    while (j < labels.size() && labels[j] == labels[i]) ++j;
    runs.push_back(labels[i]);
    for (std::size_t len = j - i;; len >>= 7) {
      runs.push_back(std::uint8_t((len & 0x7f) | (len >= 0x80 ? 0x80 : 0)));
      if (len < 0x80) break;
    }
    i = j;
  }
  bin::write<std::uint64_t>(os, labels.size());
  bin::write_vector(os, runs);
}
std::vector<std::uint8_t> read_label_runs(std::istream& is) {
  const auto n = bin::read<std::uint64_t>(is);
  const auto runs = bin::read_vector<std::uint8_t>(is);
  if (n > bin::kMaxElements) throw data_error("corrupt binary data: label count");
  std::vector<std::uint8_t> labels;
  labels.reserve(n);
  for (std::size_t r = 0; r < runs.size();) {
    const std::uint8_t value = runs[r++];
    std::uint64_t len = 0;
    for (int shift = 0;; shift += 7) {
      if (r >= runs.size() || shift > 35) throw data_error("corrupt binary data: label run");
      len |= std::uint64_t(runs[r] & 0x7f) << shift;
      if (!(runs[r++] & 0x80)) break;
    }
    if (len == 0 || len > n - labels.size()) throw data_error("corrupt binary data: label run");
    labels.insert(labels.end(), len, value);
  }
  if (labels.size() != n) throw data_error("corrupt binary data: label count");
  return labels;
}

void write_segment(const Segment& s, std::ostream& os) {
  write_indices(os, s.indices);
  bin::write(os, s.centroid.x()), bin::write(os, s.centroid.y()), bin::write(os, s.centroid.z());
  bin::write(os, s.bbox);
  bin::write(os, std::int32_t(s.part_of));
}
Segment read_segment(std::istream& is) {
  Segment s;
  s.indices = read_indices(is);
  float x = bin::read<float>(is), y = bin::read<float>(is), z = bin::read<float>(is);
  s.centroid = Eigen::Vector3f(x, y, z);
  s.bbox = bin::read<BoundingBox>(is);
  s.part_of = bin::read<std::int32_t>(is);
  return s;
}

// --- Detection
void write_detection(const Detection& d, std::ostream& os) {
  bin::write(os, d.segment);
  bin::write_string(os, d.label);
  bin::write(os, d.confidence);
  write_scores(d.scores, os);
  for (int i = 0; i < 3; ++i) bin::write(os, d.position[i]);
  bin::write<std::uint64_t>(os, d.point_count);
}
Detection read_detection(std::istream& is) {
  Detection d;
  d.segment = bin::read<int>(is);
  d.label = bin::read_string(is);
  d.confidence = bin::read<float>(is);
  d.scores = read_scores(is);
  for (int i = 0; i < 3; ++i) d.position[i] = bin::read<double>(is);
  d.point_count = bin::read<std::uint64_t>(is);
  return d;
}

// --- Frame: the cloud as raw points (PointXYZRGBA is plain data), then metadata.
void write_frame(const Frame& f, std::ostream& os) {
  const bool has_cloud = static_cast<bool>(f.cloud);
  bin::write(os, has_cloud);
  if (has_cloud) {
    bin::write<std::uint32_t>(os, f.cloud->width);
    bin::write<std::uint32_t>(os, f.cloud->height);
    bin::write(os, f.cloud->is_dense);
    std::vector<pcl::PointXYZRGBA> pts(f.cloud->points.begin(), f.cloud->points.end());
    bin::write_vector(os, pts);
  }
  bin::write(os, f.intrinsics);
  for (int i = 0; i < 16; ++i) bin::write(os, f.camera_pose.matrix().data()[i]);
  bin::write(os, f.has_pose);
  bin::write(os, f.timestamp);
  bin::write_string(os, f.object_label);
  bin::write(os, f.object_id);
  bin::write(os, f.viewing_angle);
  bin::write(os, f.distance);
  bin::write_vector(os, f.instance_labels);
  bin::write_vector(os, f.class_labels);
}
Frame read_frame(std::istream& is) {
  Frame f;
  if (bin::read<bool>(is)) {
    auto cloud = std::make_shared<Frame::Cloud>();
    auto w = bin::read<std::uint32_t>(is), h = bin::read<std::uint32_t>(is);
    bool dense = bin::read<bool>(is);
    auto pts = bin::read_vector<pcl::PointXYZRGBA>(is);
    if (pts.size() != std::size_t(w) * h) throw data_error("corrupt frame: point count does not match width x height");
    cloud->points.assign(pts.begin(), pts.end());
    cloud->width = w;
    cloud->height = h;
    cloud->is_dense = dense;
    f.cloud = cloud;
  }
  f.intrinsics = bin::read<Intrinsics>(is);
  for (int i = 0; i < 16; ++i) f.camera_pose.matrix().data()[i] = bin::read<double>(is);
  f.has_pose = bin::read<bool>(is);
  f.timestamp = bin::read<double>(is);
  f.object_label = bin::read_string(is);
  f.object_id = bin::read<int>(is);
  f.viewing_angle = bin::read<double>(is);
  f.distance = bin::read<double>(is);
  f.instance_labels = bin::read_vector<std::uint16_t>(is);
  f.class_labels = bin::read_vector<std::uint8_t>(is);
  return f;
}

// --- SemanticMap
void write_map(const SemanticMap& m, std::ostream& os) {
  bin::write_string(os, m.sequence);
  write_list(os, m.objects, [](const MapObject& o, std::ostream& s) {
    bin::write(s, o.id);
    bin::write_string(s, o.label);
    for (int i = 0; i < 3; ++i) bin::write(s, o.position[i]);
    bin::write<std::uint64_t>(s, o.views);
    write_scores(o.scores, s);
    std::vector<std::uint64_t> sv(o.sector_views.begin(), o.sector_views.end());
    bin::write_vector(s, sv);
  });
}
SemanticMap read_map(std::istream& is) {
  SemanticMap m;
  m.sequence = bin::read_string(is);
  m.objects = read_list<MapObject>(is, [](std::istream& s) {
    MapObject o;
    o.id = bin::read<int>(s);
    o.label = bin::read_string(s);
    for (int i = 0; i < 3; ++i) o.position[i] = bin::read<double>(s);
    o.views = bin::read<std::uint64_t>(s);
    o.scores = read_scores(s);
    auto sv = bin::read_vector<std::uint64_t>(s);
    o.sector_views.assign(sv.begin(), sv.end());
    return o;
  });
  return m;
}

// --- ViewTruth
void write_view_truth(const ViewTruth& t, std::ostream& os) {
  bin::write_string(os, t.object_label);
  bin::write(os, std::int32_t(t.object_id));
  bin::write(os, t.has_instances);
  bin::write(os, t.viewing_angle);
  bin::write(os, t.distance);
  write_list(os, t.segments, [](const SegmentTruth& s, std::ostream& o) {
    bin::write(o, s.object_pixels);
    bin::write(o, s.coverage);
  });
}
ViewTruth read_view_truth(std::istream& is) {
  ViewTruth t;
  t.object_label = bin::read_string(is);
  t.object_id = bin::read<std::int32_t>(is);
  t.has_instances = bin::read<bool>(is);
  t.viewing_angle = bin::read<double>(is);
  t.distance = bin::read<double>(is);
  t.segments = read_list<SegmentTruth>(is, [](std::istream& i) {
    SegmentTruth s;
    s.object_pixels = bin::read<std::uint64_t>(i);
    s.coverage = bin::read<double>(i);
    return s;
  });
  return t;
}

template <class T, class F>
Json list_json(const std::vector<T>& v, F&& f) {
  Json a = Json::array();
  for (const auto& x : v) a.push_back(f(x));
  return a;
}

}  // namespace

Json to_json(const Histogram& h) {
  return Json{{"feature", h.feature}, {"layout", h.layout}, {"bins", vec_json(h.bins)}};
}

Json to_json(const Scores& s) {
  Json o = Json::object();
  for (std::size_t i = 0; i < s.labels.size() && i < std::size_t(s.values.size()); ++i)
    o[s.labels[i]] = number_or_null(s.values[Eigen::Index(i)]);
  return o;
}

std::vector<std::string> Scores::best() const {
  std::vector<std::string> out;
  if (values.size() == 0) return out;
  const float m = values.maxCoeff();
  if (!(m > 0.0f)) return out;
  for (Eigen::Index i = 0; i < values.size() && std::size_t(i) < labels.size(); ++i)
    if (values[i] == m) out.push_back(labels[std::size_t(i)]);
  return out;
}

Json to_json(const Segment& s) {
  Json j{{"points", s.point_count()}, {"centroid", vec_json(s.centroid)}};
  if (!s.bbox.empty()) j["bbox"] = {s.bbox.x0, s.bbox.y0, s.bbox.x1, s.bbox.y1};
  if (s.part_of >= 0) j["part_of"] = s.part_of;
  return j;
}

Json to_json(const Detection& d) {
  return Json{{"segment", d.segment},
              {"label", d.label},
              {"confidence", d.confidence},
              {"scores", to_json(d.scores)},
              {"position", vec_json(d.position)},
              {"points", d.point_count}};
}

Json to_json(const Frame& f) {
  Json j = Json::object();
  if (f.cloud) {
    std::size_t valid = 0;
    for (const auto& p : f.cloud->points) valid += std::isfinite(p.z) ? 1 : 0;
    j["width"] = f.cloud->width;
    j["height"] = f.cloud->height;
    j["points"] = f.cloud->size();
    j["valid_points"] = valid;
  }
  j["intrinsics"] = {
      {"fx", f.intrinsics.fx}, {"fy", f.intrinsics.fy}, {"cx", f.intrinsics.cx}, {"cy", f.intrinsics.cy}};
  if (f.has_pose) {
    Json m = Json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.push_back(f.camera_pose.matrix()(r, c));
    j["camera_pose"] = m;
  }
  if (!f.object_label.empty()) j["object_label"] = f.object_label;
  if (f.object_id >= 0) j["object_id"] = f.object_id;
  if (std::isfinite(f.viewing_angle)) j["viewing_angle"] = f.viewing_angle;
  if (std::isfinite(f.distance)) j["distance"] = f.distance;
  j["has_instance_labels"] = !f.instance_labels.empty();
  return j;
}

Json to_json(const SemanticMap& m) {
  return Json{{"sequence", m.sequence}, {"objects", list_json(m.objects, [](const MapObject& o) {
                                           Json j{{"id", o.id},
                                                  {"label", o.label},
                                                  {"position", vec_json(o.position)},
                                                  {"views", o.views},
                                                  {"scores", to_json(o.scores)}};
                                           if (!o.sector_views.empty()) j["sector_views"] = o.sector_views;
                                           return j;
                                         })}};
}

Json to_json(const ViewTruth& t) {
  Json j{{"object_label", t.object_label},
         {"object_id", t.object_id},
         {"has_instances", t.has_instances},
         {"viewing_angle", number_or_null(t.viewing_angle)},
         {"distance", number_or_null(t.distance)}};
  j["segments"] = list_json(t.segments, [](const SegmentTruth& s) {
    return Json{{"object_pixels", s.object_pixels}, {"coverage", number_or_null(s.coverage)}};
  });
  return j;
}

void register_geometry_types(Registry& r) {
  r.type<Plane>(
      "A plane ax+by+cz+d=0 (camera frame)",
      [](const Plane& p) {
        return Json{{"coefficients", vec_json(p.coefficients)}, {"valid", p.valid}};
      },
      [](const Plane& p, std::ostream& os) {
        for (int i = 0; i < 4; ++i) bin::write(os, p.coefficients[i]);
        bin::write(os, p.valid);
      },
      [](std::istream& is) {
        Plane p;
        for (int i = 0; i < 4; ++i) p.coefficients[i] = bin::read<float>(is);
        p.valid = bin::read<bool>(is);
        return p;
      });
  r.type<Indices>(
      "A subset of a frame's points",
      [](const Indices& i) {
        return Json{{"points", i.indices.size()}};
      },
      [](const Indices& i, std::ostream& os) { bin::write_vector(os, i.indices); },
      [](std::istream& is) { return Indices{bin::read_vector<int>(is)}; });
  r.type<Normals>(
      "Per-point normals of a frame",
      [](const Normals& n) {
        return Json{{"points", n.normals ? n.normals->size() : 0}};
      },
      [](const Normals& n, std::ostream& os) {
        std::vector<pcl::Normal> v;
        if (n.normals) v.assign(n.normals->points.begin(), n.normals->points.end());
        bin::write<std::uint32_t>(os, n.normals ? n.normals->width : 0);
        bin::write<std::uint32_t>(os, n.normals ? n.normals->height : 0);
        bin::write_vector(os, v);
      },
      [](std::istream& is) {
        auto c = std::make_shared<pcl::PointCloud<pcl::Normal>>();
        auto w = bin::read<std::uint32_t>(is), h = bin::read<std::uint32_t>(is);
        auto v = bin::read_vector<pcl::Normal>(is);
        if (v.size() != std::size_t(w) * h) throw data_error("corrupt normals: size does not match width x height");
        c->points.assign(v.begin(), v.end());
        c->width = w;
        c->height = h;
        return Normals{c};
      });
  r.type<LabelImage>(
      "A per-pixel label image",
      [](const LabelImage& l) {
        std::map<int, std::size_t> counts;
        for (auto v : l.labels) ++counts[v];
        Json c = Json::object();
        for (auto& [k, n] : counts) c[std::to_string(k)] = n;
        return Json{{"width", l.width}, {"height", l.height}, {"counts", c}};
      },
      [](const LabelImage& l, std::ostream& os) {
        bin::write(os, l.width), bin::write(os, l.height);
        write_label_runs(os, l.labels);
      },
      [](std::istream& is) {
        LabelImage l;
        l.width = bin::read<int>(is), l.height = bin::read<int>(is);
        l.labels = read_label_runs(is);
        return l;
      });
}

void register_shared_types(Registry& r) {
  register_geometry_types(r);
  r.type<Frame>(
      "An RGB-D frame: organized cloud, intrinsics, camera pose, ground truth",
      [](const Frame& f) { return to_json(f); }, write_frame, read_frame);
  r.type<Segments>(
      "Object candidates of a frame (point indices, centroid, bounding box)",
      [](const Segments& s) { return list_json(s, [](const Segment& x) { return to_json(x); }); },
      [](const Segments& s, std::ostream& os) { write_list(os, s, write_segment); },
      [](std::istream& is) { return read_list<Segment>(is, read_segment); }, true);
  r.type<Histogram>(
      "A global feature histogram (L1-normalised) with its layout", [](const Histogram& h) { return to_json(h); },
      write_hist, read_hist);
  r.type<Histograms>(
      "One histogram per segment",
      [](const Histograms& s) { return list_json(s, [](const Histogram& x) { return to_json(x); }); },
      [](const Histograms& s, std::ostream& os) { write_list(os, s, write_hist); },
      [](std::istream& is) { return read_list<Histogram>(is, read_hist); }, true);
  r.type<Scores>(
      "Per-label confidences for one candidate", [](const Scores& s) { return to_json(s); }, write_scores, read_scores);
  r.type<ScoresList>(
      "One Scores per segment",
      [](const ScoresList& s) { return list_json(s, [](const Scores& x) { return to_json(x); }); },
      [](const ScoresList& s, std::ostream& os) { write_list(os, s, write_scores); },
      [](std::istream& is) { return read_list<Scores>(is, read_scores); }, true);
  r.type<Detection>(
      "A recognised candidate with its map position", [](const Detection& d) { return to_json(d); }, write_detection,
      read_detection);
  r.type<Detections>(
      "The recognised candidates of a frame",
      [](const Detections& s) { return list_json(s, [](const Detection& x) { return to_json(x); }); },
      [](const Detections& s, std::ostream& os) { write_list(os, s, write_detection); },
      [](std::istream& is) { return read_list<Detection>(is, read_detection); }, true);
  r.type<ViewTruth>(
      "A sample's ground truth for training: its object, and per segment that object's pixels",
      [](const ViewTruth& t) { return to_json(t); }, write_view_truth, read_view_truth);
  r.type<SemanticMap>(
      "The map of recognised objects of a sequence", [](const SemanticMap& m) { return to_json(m); }, write_map,
      read_map);
}

}  // namespace homesight
