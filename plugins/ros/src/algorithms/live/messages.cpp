#include "algorithms/live/messages.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

namespace homesight::rosio {
namespace {

// A stable colour per label (hash to hue), so RViz shows a label the same way in every frame.
std_msgs::ColorRGBA colour_of(const std::string& key) {
  const double h = double(std::hash<std::string>{}(key) % 360) / 60.0;
  const double x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
  double r = 0, g = 0, b = 0;
  switch (int(h)) {
    case 0:
      r = 1, g = x;
      break;
    case 1:
      r = x, g = 1;
      break;
    case 2:
      g = 1, b = x;
      break;
    case 3:
      g = x, b = 1;
      break;
    case 4:
      r = x, b = 1;
      break;
    default:
      r = 1, b = x;
      break;
  }
  std_msgs::ColorRGBA c;
  c.r = float(0.2 + 0.8 * r), c.g = float(0.2 + 0.8 * g), c.b = float(0.2 + 0.8 * b), c.a = 1.0f;
  return c;
}

visualization_msgs::Marker delete_all(const std_msgs::Header& h, const char* ns) {
  visualization_msgs::Marker m;
  m.header = h;
  m.ns = ns;
  m.action = visualization_msgs::Marker::DELETEALL;
  return m;
}

const Detection* detection_of(const Detections* detections, std::size_t k) {
  if (!detections) return nullptr;
  for (const auto& d : *detections)
    if (d.segment == int(k)) return &d;
  return nullptr;
}

// The key a candidate's colour comes from: its label, or (unknown) its index.
std::string colour_key(const Detection* d, std::size_t k) {
  return d && !d->label.empty() ? d->label : "candidate " + std::to_string(k);
}

}  // namespace

std::string shown_label(const std::string& label) { return label.empty() ? "unknown" : label; }

visualization_msgs::MarkerArray object_markers(const Frame& frame, const Segments& segments,
                                               const Detections* detections, const std_msgs::Header& camera) {
  visualization_msgs::MarkerArray out;
  out.markers.push_back(delete_all(camera, kObjectBoxes));
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment& s = segments[k];
    if (s.part_of >= 0) continue;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
    for (int i : s.indices) {
      if (!frame.cloud || i < 0 || std::size_t(i) >= frame.cloud->size()) continue;
      const auto& p = (*frame.cloud)[std::size_t(i)];
      if (!std::isfinite(p.z)) continue;
      lo = lo.cwiseMin(p.getVector3fMap()), hi = hi.cwiseMax(p.getVector3fMap());
    }
    if (!(hi.x() >= lo.x())) lo = hi = s.centroid;  // no valid point: a box at the centroid
    const Detection* d = detection_of(detections, k);
    const std::string label = shown_label(d ? d->label : "");
    visualization_msgs::Marker box;
    box.header = camera;
    box.ns = kObjectBoxes;
    box.id = int(k);
    box.type = visualization_msgs::Marker::CUBE;
    box.action = visualization_msgs::Marker::ADD;
    const Eigen::Vector3f centre = 0.5f * (lo + hi), size = (hi - lo).cwiseMax(Eigen::Vector3f::Constant(0.01f));
    box.pose.position.x = centre.x(), box.pose.position.y = centre.y(), box.pose.position.z = centre.z();
    box.pose.orientation.w = 1.0;
    box.scale.x = size.x(), box.scale.y = size.y(), box.scale.z = size.z();
    box.color = colour_of(colour_key(d, k));
    box.color.a = 0.4f;
    box.text = label;
    out.markers.push_back(box);

    visualization_msgs::Marker text;
    text.header = camera;
    text.ns = kObjectLabels;
    text.id = int(k);
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.action = visualization_msgs::Marker::ADD;
    text.pose.position.x = s.centroid.x(), text.pose.position.y = s.centroid.y(), text.pose.position.z = s.centroid.z();
    text.pose.orientation.w = 1.0;
    text.scale.z = 0.12;
    text.color.r = text.color.g = text.color.b = text.color.a = 1.0f;
    char score[32];
    std::snprintf(score, sizeof score, " %.3f", d ? double(d->confidence) : 0.0);
    text.text = label + score;
    out.markers.push_back(text);
  }
  return out;
}

visualization_msgs::MarkerArray map_markers(const SemanticMap& map, const std_msgs::Header& h) {
  visualization_msgs::MarkerArray out;
  out.markers.push_back(delete_all(h, kMapObjects));
  for (const MapObject& o : map.objects) {
    visualization_msgs::Marker m;
    m.header = h;
    m.ns = kMapObjects;
    m.id = o.id;
    m.type = visualization_msgs::Marker::SPHERE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = o.position.x(), m.pose.position.y = o.position.y(), m.pose.position.z = o.position.z();
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = 0.25;
    m.color = colour_of(o.label.empty() ? "object " + std::to_string(o.id) : o.label);
    m.text = shown_label(o.label);
    out.markers.push_back(m);
    visualization_msgs::Marker t = m;
    t.ns = kMapLabels;
    t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    t.pose.position.z += 0.3;
    t.scale.x = t.scale.y = 0, t.scale.z = 0.15;
    t.color.r = t.color.g = t.color.b = t.color.a = 1.0f;
    t.text = shown_label(o.label) + " (" + std::to_string(o.views) + (o.views == 1 ? " view)" : " views)");
    out.markers.push_back(t);
  }
  return out;
}

sensor_msgs::PointCloud2 segments_cloud(const Frame& frame, const Segments& segments, const Detections* detections,
                                        const std_msgs::Header& camera) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (segments[k].part_of >= 0 || !frame.cloud) continue;
    const std_msgs::ColorRGBA c = colour_of(colour_key(detection_of(detections, k), k));
    for (int i : segments[k].indices) {
      if (i < 0 || std::size_t(i) >= frame.cloud->size()) continue;
      const auto& p = (*frame.cloud)[std::size_t(i)];
      pcl::PointXYZRGB q(std::uint8_t(c.r * 255), std::uint8_t(c.g * 255), std::uint8_t(c.b * 255));
      q.x = p.x, q.y = p.y, q.z = p.z;
      cloud.push_back(q);
    }
  }
  sensor_msgs::PointCloud2 msg;
  pcl::toROSMsg(cloud, msg);
  msg.header = camera;
  return msg;
}

}  // namespace homesight::rosio
