#include "cloud_pool.h"

namespace homesight::io::sim {

CloudPool<pcl::PointXYZRGBA>& frame_cloud_pool() {
  static CloudPool<pcl::PointXYZRGBA> pool(4);
  return pool;
}

}  // namespace homesight::io::sim
