#pragma once
// Rooms: a floor (wood, tiles or carpet), 2-4 walls (windows letting sunlight in), and clutter
// the segmentation must not take for objects: a cupboard large enough to look like a wall, a
// door, power cords on the floor.
#include <string>
#include <vector>

#include "rng.h"
#include "scene.h"

namespace homesight::io::sim {

enum class FloorKind { Wood, Tiles, Carpet };
const char* to_string(FloorKind k);

// Walls are numbered around the room x in [0, size_x], y in [0, size_y]:
// 0: y = 0, 1: x = size_x, 2: y = size_y, 3: x = 0 (counter-clockwise).
struct WallFrame {
  Vec3 origin;  // the wall's start corner on the floor
  Vec3 along;   // unit, along the wall (counter-clockwise)
  Vec3 inward;  // unit, into the room
  float length;
};

struct RoomSpec {
  float size_x = 6.0f, size_y = 5.0f, wall_height = 2.6f;
  FloorKind floor = FloorKind::Wood;
  Vec3 floor_colour{0.42f, 0.26f, 0.13f};
  Vec3 wall_colour{0.7f, 0.68f, 0.62f};
  bool walls[4] = {true, true, true, true};
  float floor_margin = 0.3f;  // floor beyond the room (open sides: much more)

  struct Opening {  // a window
    int wall;
    float along, width, sill, height;
  };
  struct Fixture {  // a cupboard or a door against a wall
    enum Kind { Cupboard, Door } kind;
    int wall;
    float along, width, depth, height;
    Vec3 colour;
  };
  struct Cord {
    Vec3 a, b;  // on the floor
    Vec3 colour;
  };
  std::vector<Opening> windows;
  std::vector<Fixture> fixtures;
  std::vector<Cord> cords;
  Vec3 sky{3.0f, 3.0f, 3.2f};  // radiance seen through the windows (over-exposes)

  WallFrame wall(int w) const;
};

// A floor-plan rectangle (for keeping objects off fixtures and each other).
struct Footprint {
  float x, y, yaw;  // centre and orientation
  float hx, hy;     // half sizes
};
bool overlaps(const Footprint& a, const Footprint& b, float margin);
float distance_to(const Footprint& f, float px, float py);  // 0 inside
std::vector<Footprint> fixture_footprints(const RoomSpec& room);

// Add the room to the scene (floor, walls with window openings and sky, fixtures, cords) and
// register the windows for sunlight.
void build_room(const RoomSpec& room, Scene& scene);

// Random floor, colours, windows and clutter for a room of the given size.
RoomSpec random_room(Rng& rng, float size_x, float size_y, int wall_count, int max_windows, bool clutter);

}  // namespace homesight::io::sim
