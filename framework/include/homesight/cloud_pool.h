#pragma once
// Recycled point clouds for per-frame outputs. A VGA cloud is megabytes (9.8 MB of XYZRGBA, as much
// of normals); allocated afresh for every frame it comes from the kernel as new pages, and on the
// development VM mapping and zeroing them costs ~0.7 ms per MB — more than filling them. A cloud
// taken from a pool goes back to it (capacity kept, pages mapped) when its last holder lets go,
// on whatever thread that is; clouds may outlive the pool.
#include <pcl/point_cloud.h>

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace homesight {

template <class Point>
class CloudPool {
 public:
  using Cloud = pcl::PointCloud<Point>;
  // What a recycled cloud holds: no points (an empty cloud), or the points it had when let go
  // (for a producer that rewrites only what changed since, and knows what that is).
  enum class Points { cleared, kept };

  // Keeps at most `max_kept` idle clouds; more come back only to be freed.
  explicit CloudPool(std::size_t max_kept, Points recycled = Points::cleared) : store_(std::make_shared<Store>()) {
    store_->max_kept = max_kept;
    store_->keep_points = recycled == Points::kept;
    store_->idle.reserve(max_kept);  // giving a cloud back never allocates (it runs in a deleter)
  }
  CloudPool(const CloudPool&) = delete;
  CloudPool& operator=(const CloudPool&) = delete;

  // An empty cloud with a default header, origin and orientation, and the capacity of an earlier
  // one when one is idle (with Points::kept: that cloud's points, and 0 × 0 width and height).
  std::shared_ptr<Cloud> acquire() {
    std::unique_ptr<Cloud> cloud;
    {
      std::lock_guard<std::mutex> lock(store_->mutex);
      if (!store_->idle.empty()) {
        cloud = std::move(store_->idle.back());
        store_->idle.pop_back();
      }
    }
    if (!cloud) cloud = std::make_unique<Cloud>();
    auto give_back = [store = store_](Cloud* c) {
      std::unique_ptr<Cloud> owned(c);
      // Everything but the points' capacity reset, so a reused cloud equals a new one (but for
      // its points, with Points::kept).
      if (!store->keep_points) owned->points.clear();
      owned->width = owned->height = 0;
      owned->is_dense = true;
      owned->header = pcl::PCLHeader();
      owned->sensor_origin_ = Eigen::Vector4f::Zero();
      owned->sensor_orientation_ = Eigen::Quaternionf::Identity();
      std::lock_guard<std::mutex> lock(store->mutex);
      if (store->idle.size() < store->max_kept) store->idle.push_back(std::move(owned));
    };
    return std::shared_ptr<Cloud>(cloud.release(), give_back);
  }

  std::size_t idle() const {
    std::lock_guard<std::mutex> lock(store_->mutex);
    return store_->idle.size();
  }

 private:
  struct Store {
    mutable std::mutex mutex;
    std::vector<std::unique_ptr<Cloud>> idle;
    std::size_t max_kept = 0;
    bool keep_points = false;
  };
  std::shared_ptr<Store> store_;  // shared with every cloud out
};

}  // namespace homesight
