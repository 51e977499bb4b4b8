#include "cloud_pool.h"

#include <mutex>
#include <vector>

namespace homesight::io::sim {

struct CloudPool::Store {
  mutable std::mutex mutex;
  std::vector<std::unique_ptr<Frame::Cloud>> idle;
  std::size_t max_kept = 0;
};

CloudPool::CloudPool(std::size_t max_kept) : store_(std::make_shared<Store>()) {
  store_->max_kept = max_kept;
  store_->idle.reserve(max_kept);  // giving a cloud back never allocates (it runs in a deleter)
}

std::shared_ptr<Frame::Cloud> CloudPool::acquire() {
  std::unique_ptr<Frame::Cloud> cloud;
  {
    std::lock_guard<std::mutex> lock(store_->mutex);
    if (!store_->idle.empty()) {
      cloud = std::move(store_->idle.back());
      store_->idle.pop_back();
    }
  }
  if (!cloud) cloud = std::make_unique<Frame::Cloud>();
  auto give_back = [store = store_](Frame::Cloud* c) {
    std::unique_ptr<Frame::Cloud> owned(c);
    // Reset everything but the points' capacity, so a reused cloud equals a new one.
    owned->points.clear();
    owned->width = owned->height = 0;
    owned->is_dense = true;
    owned->header = pcl::PCLHeader();
    owned->sensor_origin_ = Eigen::Vector4f::Zero();
    owned->sensor_orientation_ = Eigen::Quaternionf::Identity();
    std::lock_guard<std::mutex> lock(store->mutex);
    if (store->idle.size() < store->max_kept) store->idle.push_back(std::move(owned));
  };
  return std::shared_ptr<Frame::Cloud>(cloud.release(), give_back);
}

std::size_t CloudPool::idle() const {
  std::lock_guard<std::mutex> lock(store_->mutex);
  return store_->idle.size();
}

CloudPool& frame_cloud_pool() {
  static CloudPool pool(4);
  return pool;
}

}  // namespace homesight::io::sim
