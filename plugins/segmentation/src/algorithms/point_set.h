#pragma once
// A list of a frame's points with their coordinates in separate arrays. Wall removal makes
// several passes over the same points (RANSAC's refit, count and split, plane after plane) and
// the voxel grid one more: 12 bytes a point in arrays that vectorise read faster than the
// cloud's 32-byte points through an index list.
#include <memory>
#include <utility>
#include <vector>

#include "algorithms/cloud_view.h"

namespace homesight::seg {

// An allocator whose resize() leaves new elements uninitialised: the stages size their output
// arrays to the most they can hold and fill them, and zeroing megabytes first was 4% of
// segmentation.geometric's time.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <class T>
using Buffer = std::vector<T, DefaultInitAllocator<T>>;

struct PointSet {
  Buffer<int> index;  // into the frame, ascending
  Buffer<float> x, y, z;

  std::size_t size() const { return index.size(); }
  bool empty() const { return index.empty(); }
  void resize(std::size_t n) { index.resize(n), x.resize(n), y.resize(n), z.resize(n); }
};

// The points `indices` (ascending) of `view`.
PointSet gather(const CloudView& view, const std::vector<int>& indices);

// a ∪ b for disjoint sets, ascending.
PointSet merge(const PointSet& a, const PointSet& b);

}  // namespace homesight::seg
