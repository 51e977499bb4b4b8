#pragma once
// A small open-addressing map from 64-bit keys to dense ids (0, 1, 2, ... in first-insertion
// order). The voxel grid and the clustering grid look up hundreds of thousands of cells per
// frame; std::unordered_map's node allocations alone would cost milliseconds. A slot holds its
// key and id together, so a probe touches one cache line.
#include <cstdint>
#include <vector>

namespace homesight::seg {

class FlatIdMap {
 public:
  explicit FlatIdMap(std::size_t expected = 1024) { reserve(expected); }

  void reserve(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < expected * 2) cap <<= 1;
    slots_.assign(cap, Slot{kEmpty, -1});
    mask_ = cap - 1;
    size_ = 0;
  }
  // The id of `key`, inserting it (with the next id) when new.
  int insert(std::uint64_t key) {
    if ((size_ + 1) * 2 > slots_.size()) grow();
    std::size_t slot = hash(key) & mask_;
    while (true) {
      Slot& s = slots_[slot];
      if (s.key == key) return s.id;
      if (s.key == kEmpty) {
        s.key = key;
        s.id = int(size_);
        return int(size_++);
      }
      slot = (slot + 1) & mask_;
    }
  }
  // The id of `key`, or -1.
  int find(std::uint64_t key) const {
    std::size_t slot = hash(key) & mask_;
    while (true) {
      const Slot& s = slots_[slot];
      if (s.key == key) return s.id;
      if (s.key == kEmpty) return -1;
      slot = (slot + 1) & mask_;
    }
  }
  std::size_t size() const { return size_; }

  // Pack three signed cell coordinates (each within ±2^20) into one key.
  static constexpr std::int32_t kCellOffset = 1 << 20;
  static std::uint64_t cell_key(std::int64_t x, std::int64_t y, std::int64_t z) {
    return offset_cell_key(std::uint64_t(x + kCellOffset), std::uint64_t(y + kCellOffset),
                           std::uint64_t(z + kCellOffset));
  }
  // The same from coordinates already offset by kCellOffset (each in [0, 2^21)).
  static std::uint64_t offset_cell_key(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
    return (x << 42) | (y << 21) | z;
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return std::size_t(k);
  }
  struct Slot {
    std::uint64_t key;
    int id;
  };
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    const std::size_t n = size_;
    reserve(old.size());  // doubles: reserve() sizes for 2x the expected count
    for (const Slot& s : old)
      if (s.key != kEmpty) place(s.key, s.id);
    size_ = n;
  }
  void place(std::uint64_t key, int id) {
    std::size_t slot = hash(key) & mask_;
    while (slots_[slot].key != kEmpty) slot = (slot + 1) & mask_;
    slots_[slot] = Slot{key, id};
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
};

}  // namespace homesight::seg
