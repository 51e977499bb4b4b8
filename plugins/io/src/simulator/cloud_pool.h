#pragma once
// Recycled frame clouds. A VGA XYZRGBA cloud is 9.8 MB; allocated afresh for every frame it comes
// from the kernel as new pages, and zeroing and mapping them cost ~8 ms per frame on the
// development machine — a fifth of a render. A cloud taken from the pool goes back to it (capacity
// kept, pages already mapped) when its last holder lets go, on whatever thread that is.
#include <cstddef>
#include <memory>

#include "homesight/types/frame.h"

namespace homesight::io::sim {

class CloudPool {
 public:
  // Keeps at most `max_kept` idle clouds; more come back only to be freed.
  explicit CloudPool(std::size_t max_kept);
  CloudPool(const CloudPool&) = delete;
  CloudPool& operator=(const CloudPool&) = delete;

  // An empty cloud with default header, origin and orientation, and the capacity of an earlier one
  // when one is idle.
  std::shared_ptr<Frame::Cloud> acquire();
  std::size_t idle() const;

 private:
  struct Store;
  std::shared_ptr<Store> store_;  // shared with every cloud out, so clouds may outlive the pool
};

// The renderer's pool: four idle clouds at most (39 MB for VGA), enough for the frames two render
// threads have in flight downstream.
CloudPool& frame_cloud_pool();

}  // namespace homesight::io::sim
