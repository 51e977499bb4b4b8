#pragma once
// The semantic map picture (thesis figure 1-2): a top-down map with the floor area seen, the robot's
// trail, and each object at its position with a label box (snapshot of its best view, label,
// confidence, views). Drawn twice from one layout: PNG (OpenCV) and SVG (text).
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace homesight::fusion {

struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels, x0 < x1, y0 < y1
  bool intersects(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

struct LabelRequest {
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  // the object's marker, pixels
  double width = 0, height = 0;                      // the label box
};

// Greedy label placement: each box in turn (in the order given) goes to the first free spot on
// rings of growing distance around its anchor (16 directions per ring, starting to the upper
// right), free meaning it intersects neither an already placed box nor any object's marker
// (a square of side 2 * marker_radius around each anchor). Always succeeds (rings grow until a
// spot is free), so no two boxes overlap.
std::vector<Box> place_labels(const std::vector<LabelRequest>& requests, double marker_radius, double gap = 6.0);

enum class MapLabelKind { Decided, Undecided, Unknown };

struct MapPictureObject {
  int id = -1;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // map floor plane, metres
  std::string label;                                   // as written ("undecided", "unknown", a name)
  MapLabelKind kind = MapLabelKind::Unknown;
  double confidence = 0;
  std::size_t views = 0;
  cv::Mat snapshot;           // BGR, any size (empty = none)
  std::string snapshot_path;  // relative to the picture, for the SVG (empty = none)
};

struct MapPictureInput {
  std::string title;
  double cell_size = 0.05;                       // metres
  std::vector<std::pair<int, int>> floor_cells;  // floor cells seen (x / cell_size, y / cell_size), any order
  std::vector<Eigen::Vector2d> trail;            // robot positions, map floor plane, in time order
  std::vector<MapPictureObject> objects;
  double pixels_per_metre = 80;
  int thumbnail = 48;  // longest side of a snapshot in a label box, pixels
};

struct MapPicture {
  cv::Mat png;                           // BGR
  std::string svg;                       // a complete SVG document
  std::vector<Box> boxes;                // the label boxes, canvas pixels, one per object (input order)
  std::vector<Eigen::Vector2d> markers;  // each object's marker, canvas pixels
  std::vector<std::string> texts;        // each label box's first line
};

MapPicture draw_map(const MapPictureInput& in);

// "a < b & c" -> "a &lt; b &amp; c"
std::string xml_escape(const std::string& s);

}  // namespace homesight::fusion
