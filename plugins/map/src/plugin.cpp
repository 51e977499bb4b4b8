// The map plugin: the semantic map picture (thesis figure 1-2), the floor-aligned map frame and
// the room's walls.
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::fusion::register_<part>).
#define MAP_PARTS(X) \
  X(semantic_map)    \
  X(align_to_floor)  \
  X(map_walls)  // map.walls (+ the MapWalls type)
HOMESIGHT_PLUGIN_PARTS(homesight::fusion, register_map, MAP_PARTS)

HOMESIGHT_PLUGIN("map", "0.1.0", register_map)
