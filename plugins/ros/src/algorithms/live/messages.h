#pragma once
// What `homesight ros` publishes, built from a frame's pipeline values with ROS's own message
// types (visualization_msgs, sensor_msgs via pcl_conversions); docs/ros.md documents the
// conventions. Pure functions: the tests check them without a master.
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include "homesight/types/detection.h"
#include "homesight/types/frame.h"
#include "homesight/types/segment.h"
#include "homesight/types/semantic_map.h"

namespace homesight::rosio {

// Namespaces of the markers, so a subscriber (or RViz's marker display) can pick them.
inline constexpr const char* kObjectBoxes = "homesight/objects";
inline constexpr const char* kObjectLabels = "homesight/object_labels";
inline constexpr const char* kMapObjects = "homesight/map";
inline constexpr const char* kMapLabels = "homesight/map_labels";

// The label shown for a candidate or map object: "" becomes "unknown".
std::string shown_label(const std::string& label);

// /homesight/objects: a DELETEALL marker (clears the previous frame's), then per candidate k
// (segments that are not part_of another) a CUBE (ns homesight/objects, id k: pose = the centre
// of the candidate's axis-aligned 3D box, scale = its size, text = the label) and a
// TEXT_VIEW_FACING (ns homesight/object_labels, id k: position = the centroid, text = "LABEL
// SCORE" with the score to 3 decimals). Header: the camera frame at the frame's stamp.
// Label and score from the detection of segment k when `detections` has one, else unknown 0.
visualization_msgs::MarkerArray object_markers(const Frame& frame, const Segments& segments,
                                               const Detections* detections, const std_msgs::Header& camera);

// /homesight/markers: a DELETEALL marker, then per map object a SPHERE (ns homesight/map, id =
// the object's id, position in the map frame) and a TEXT_VIEW_FACING above it (ns
// homesight/map_labels, text "LABEL (N views)").
visualization_msgs::MarkerArray map_markers(const SemanticMap& map, const std_msgs::Header& map_frame);

// /homesight/segments: the candidates' points (camera frame) as XYZRGB, each candidate in its
// label's colour (unknown: a colour per candidate).
sensor_msgs::PointCloud2 segments_cloud(const Frame& frame, const Segments& segments, const Detections* detections,
                                        const std_msgs::Header& camera);

}  // namespace homesight::rosio
