#pragma once
// The on-disk layouts of RGB-D sequences io.rgbd reads: which colour image goes with which depth
// image, and which pose with which pair. Listing only looks at names and small text files; the
// images are read later, per sample.
#include <string>
#include <vector>

#include "algorithms/formats/poses.h"

namespace homesight::io::rgbd {

enum class Layout { Tum, Slambook, SevenScenes, Pairs };
const char* layout_name(Layout l);
// Layout default depth scale (units per metre): TUM 5000, slambook and 7-Scenes millimetres.
double default_depth_scale(Layout l);
// Guesses the layout of a directory (see docs/io-formats.md).
Layout detect(const std::string& dir);

struct Entry {
  std::string id, sequence;
  int view = -1;
  std::string color, depth;
  double timestamp = 0.0;
  // Pose: given now (has_pose, pose), or a 4x4 file read when the sample is (pose_file).
  bool has_pose = false;
  poses::Parsed pose;
  std::string pose_file;
  std::string pose_text;  // the pose line, for the sample identity
  // How to read the depth image (set by the reader from the layout and its parameters).
  double depth_scale = 1000.0;       // units per metre
  unsigned short invalid_depth = 0;  // a value meaning "no depth" besides 0 (0 = none)
  // A problem found while listing that concerns only this sample (a data error at process time).
  std::string error;
};

// Each throws a config Error naming the file (and line) when the listing itself cannot be built.
// TUM RGB-D: rgb.txt, depth.txt, optional groundtruth.txt; colour/depth associated one-to-one by
// nearest timestamp within max_dt (as TUM's associate.py); poses interpolated from the ground truth.
std::vector<Entry> list_tum(const std::string& dir, double max_dt);
// slambook: color/N.png, depth/N.pgm (or .png), optional pose.txt whose k-th line is frame k.
std::vector<Entry> list_slambook(const std::string& dir);
// 7-Scenes: frame-XXXXXX.{color.png,depth.png,pose.txt} in `dir` or its seq-* subdirectories.
std::vector<Entry> list_sevenscenes(const std::string& dir);
// Plain folder: X_depth.{png,pgm} (or X.depth.png, X-depth.png) with X.png / X_color.png / X_rgb.png.
std::vector<Entry> list_pairs(const std::string& dir);
// One explicit pair.
Entry single_pair(const std::string& color, const std::string& depth);

}  // namespace homesight::io::rgbd
