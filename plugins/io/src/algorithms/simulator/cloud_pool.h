#pragma once
// The renderer's clouds come from a pool (homesight/cloud_pool.h): a fresh 9.8 MB cloud per
// frame cost ~8 ms of page mapping and zeroing, a fifth of a render.
#include "homesight/cloud_pool.h"
#include "homesight/types/frame.h"

namespace homesight::io::sim {

// Four idle clouds at most (39 MB for VGA), enough for the frames two render threads have in
// flight downstream.
CloudPool<pcl::PointXYZRGBA>& frame_cloud_pool();

}  // namespace homesight::io::sim
