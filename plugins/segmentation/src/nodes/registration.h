#pragma once
#include "homesight/registry.h"

namespace homesight::seg {
// One function per node file; plugin.cpp calls them all.
void register_calibrate_floor(Registry& r);
void register_distance_filter(Registry& r);
void register_normals(Registry& r);
void register_floor_removal(Registry& r);
void register_wall_removal(Registry& r);
void register_voxel_grid(Registry& r);
void register_project_to_floor(Registry& r);
void register_cluster(Registry& r);
void register_reject(Registry& r);
void register_geometric(Registry& r);
void register_mask(Registry& r);
void register_partial_views(Registry& r);
void register_pcl_stock(Registry& r);
void register_pcl_organized(Registry& r);
void register_timing_type(Registry& r);
}  // namespace homesight::seg
