// The segmentation plugin: thesis chapter 4 as a chain of nodes, the same chain as one composite
// node, two stock-PCL baselines, and the mask of a frame that shows one object.
#include "homesight/plugin.h"

// One line per registration function of src/nodes/ (baseline_nodes.cpp holds both PCL baselines).
#define SEGMENTATION_PARTS(X) \
  X(timing_type)              \
  X(calibrate_floor)          \
  X(distance_filter)          \
  X(normals)                  \
  X(floor_removal)            \
  X(wall_removal)             \
  X(voxel_grid)               \
  X(project_to_floor)         \
  X(cluster)                  \
  X(reject)                   \
  X(geometric)                \
  X(mask)                     \
  X(partial_views)            \
  X(pcl_stock)                \
  X(pcl_organized)
HOMESIGHT_PLUGIN_PARTS(homesight::seg, register_segmentation, SEGMENTATION_PARTS)

// 0.3.0: integral-image normals restart their prefix sums along a row every 32 columns (values
// changed in the last bits), so a cache holds no normals, nor anything computed from them, of
// 0.1.0 (nor of 0.2.0, whose 64-column blocks were reverted).
HOMESIGHT_PLUGIN("segmentation", "0.3.0", register_segmentation)
