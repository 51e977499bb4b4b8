#pragma once
// Walls found on a floor map accumulated over many views (map.walls), and the test of whether an
// object candidate lies on one.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "homesight/json.h"
#include "homesight/types/frame.h"
#include "homesight/value.h"

namespace homesight::fusion {

struct WallMapConfig {
  double cell_size = 0.05;   // metres
  int pixel_stride = 6;      // every n-th pixel of every n-th row is mapped
  double max_range = 6.0;    // points farther from the camera are not mapped (metres)
  double min_height = 0.05;  // points in [min_height, max_height] above the floor occupy a cell
  double max_height = 2.5;
  int min_hits = 3;              // points a cell needs to count as occupied (or seen)
  double occupied_share = 0.2;   // ...and the share of its points that are in the height band
  double min_length = 1.2;       // a wall is a straight run of occupied cells at least this long
  double max_gap = 0.3;          // ...with no gap longer than this
  double thickness = 0.15;       // ...within a band this wide
  double behind_depth = 0.3;     // the strip beyond a wall that must be unseen
  double max_seen_behind = 0.2;  // share of a wall's length with something seen in that strip
  double top_margin = 0.2;       // a cell's top is seen when it is this far below the view's top
  double max_topped = 0.5;       // share of a wall's cells whose top may have been seen
  int max_walls = 32;
  double on_wall_distance = 0.10;  // a candidate point this close to a wall lies on it
  double on_wall_fraction = 0.8;   // a candidate with this share of its points on walls is dropped
  int candidate_points = 500;      // points tested per candidate (evenly subsampled)
  double refit_change = 0.02;      // walls are refitted once this share of the occupied cells changed
};

// A wall in the floor map frame (x, y on the floor), from end a to end b.
struct Wall {
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  std::size_t cells = 0;     // occupied cells along it
  double seen_behind = 0.0;  // share of its length with something seen beyond it
  double length() const { return (b - a).norm(); }
  // Distance from p to the segment a-b.
  double distance(const Eigen::Vector2d& p) const;
};

// The walls of one map as a value (the node's `walls` output), ends in the frame's map frame
// (what camera_pose maps into; the camera frame for a frame without a pose), on the floor.
struct MapWall {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double length = 0.0;
  std::size_t cells = 0;
};
struct MapWalls {
  std::string map;  // the sequence, or the sample id for a frame without a pose
  std::vector<MapWall> walls;
};
Json to_json(const MapWalls& w);

// A map frame standing on the floor, as close to the world frame as it can be: z along the floor
// normal (up), z = 0 on the floor, x along the world's x axis laid on the floor (its y when x is
// nearly vertical), origin below the world's. For a world that already stands on the floor (the
// simulator's map) this is that frame, so pictures and walls need no turning. `floor` (a, b, c, d)
// is in the camera frame, `camera_to_world` the camera's pose; returns world-to-map, or nothing
// for a degenerate plane.
std::optional<Eigen::Isometry3d> level_frame(const Eigen::Vector4d& floor, const Eigen::Isometry3d& camera_to_world);

// One map: a 2-D grid on the floor of what the views saw, its straight wall runs, and the
// candidate test. The grid grows as the robot moves; walls are refitted when cells change.
class WallMap {
 public:
  explicit WallMap(const WallMapConfig& config);

  // Maps every pixel_stride-th point of `cloud` (camera frame) through camera_to_map (into the
  // floor map frame: z up, z = 0 on the floor). `floor` (camera frame, unit normal towards the
  // camera) gives each point's height when known, else the map z does.
  // With the intrinsics of an organized cloud, each cell also learns how high the view reached
  // over it, so a surface whose top was seen (a sofa's back) can be told from a wall.
  void add_frame(const Frame::Cloud& cloud, const Eigen::Isometry3d& camera_to_map,
                 const std::optional<Eigen::Vector4d>& floor, const Intrinsics* intrinsics = nullptr);
  // One point at (x, y) on the floor map and `height` above the floor (tests, unorganized use).
  void add_point(double x, double y, double height);
  // Ends a batch of add_point calls (add_frame does it itself).
  void commit();

  // The walls of the map as it is now (refitted if cells changed since the last call).
  const std::vector<Wall>& walls();
  // Share of `points` (floor map x, y) within on_wall_distance of a wall; 0 for no points.
  double on_wall_share(const std::vector<Eigen::Vector2d>& points);

  std::size_t frames() const { return frames_; }
  std::size_t occupied_cells() const { return occupied_count_; }
  std::size_t fits() const { return fits_; }
  const std::vector<Eigen::Vector2d>& trail() const { return trail_; }
  // Top-down picture (BGR): seen cells light grey, occupied dark, walls red, the trail blue.
  cv::Mat picture(int pixels_per_cell = 4) const;

 private:
  struct Cell {
    std::uint32_t hits = 0, seen = 0, stamp = 0, claim = 0;
    float top = -1e9f;   // the highest point in the height band
    float view = -1e9f;  // the highest the top image row reached over the cell (-1e9: unknown)
    bool occupied = false;
  };
  Cell* cell(long ix, long iy);  // nullptr outside the grid
  const Cell* cell(long ix, long iy) const;
  void cover(double x0, double y0, double x1, double y1);  // grows the grid over the box
  void touch(Cell& c, long ix, long iy);
  void vote(long ix, long iy, int delta);
  void rebuild_hough();
  void start(double x, double y);  // the Hough origin: the first view's place
  void refit();
  // The occupied cells within thickness / 2 of the line n·p = c, sorted along it (t).
  struct Band {
    double t;
    std::uint64_t id;
  };
  void band(Eigen::Vector2d n, double c, std::vector<Band>& out);
  static std::uint64_t key(long ix, long iy);
  Eigen::Vector2d centre(std::uint64_t key) const;
  Cell& cell_of(std::uint64_t key);
  // The share of band_[first, last)'s cells with a known view whose top was seen below it.
  double topped_share(std::size_t first, std::size_t last);
  // The pieces of band_[first, last) (a run on the line n·p = c) that are walls: cut where
  // something was seen behind it for longer than max_gap, each at least min_length, seen behind
  // along at most max_seen_behind of it (on its less seen side), at most max_topped of its cells
  // topped.
  struct Piece {
    std::size_t first, last;
    double behind;
  };
  void pieces(const Eigen::Vector2d& n, double c, std::size_t first, std::size_t last, double min_length,
              std::vector<Piece>& out);

  WallMapConfig cfg_;
  // The grid: cells [gx0_, gx0_ + gw_) x [gy0_, gy0_ + gh_), row-major.
  long gx0_ = 0, gy0_ = 0, gw_ = 0, gh_ = 0;
  std::vector<Cell> grid_;
  std::vector<std::pair<long, long>> touched_;  // cells changed since the last commit
  std::uint32_t stamp_ = 1;
  std::size_t occupied_count_ = 0;
  std::size_t changed_ = 0;  // cells that became (un)occupied since the last refit
  // Hough accumulator over the occupied cells: 90 angles x rho bins of cell_size around the
  // origin, kept up to date as cells become (un)occupied.
  std::vector<double> cos_, sin_;
  std::vector<std::int32_t> acc_;
  std::vector<std::vector<std::uint64_t>> bins_;  // the cells voting in each bin of acc_
  long rho_bins_ = 0, rho_offset_ = 0;
  bool started_ = false, hough_stale_ = true;
  double hx_ = 0, hy_ = 0, hough_radius_ = 0;
  std::vector<std::int32_t> sums_;  // refit's scratch
  std::vector<Band> band_;
  std::vector<float> slopes_;  // add_frame's scratch
  std::vector<Piece> pieces_;  // refit's scratch
  std::vector<char> seen_a_, seen_b_;
  std::vector<std::uint32_t> counts_;
  int top_row_ = -1;  // the highest image row with depth so far
  std::vector<Wall> walls_;
  std::vector<Eigen::Vector2d> trail_;
  std::size_t frames_ = 0, fits_ = 0;
};

}  // namespace homesight::fusion

namespace homesight {
HOMESIGHT_TYPE_NAME(fusion::MapWalls, "MapWalls");
}
