#pragma once
// What a reader enumerated, looked up again by sample id in process(). Sources are reentrant:
// the table is an immutable snapshot swapped in by enumerate(), so process() may run on several
// threads at once. process() before any enumerate() (a one-node test) enumerates first.
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "homesight/error.h"
#include "homesight/node.h"

namespace homesight::io {

template <class Item>
class SampleTable {
 public:
  struct Snapshot {
    std::vector<SampleInfo> infos;
    std::vector<Item> items;
    std::unordered_map<std::string, std::size_t> by_id;
  };

  // `items` and `infos` run in parallel (same order). Ids must be unique.
  void set(std::vector<SampleInfo> infos, std::vector<Item> items) {
    auto s = std::make_shared<Snapshot>();
    for (std::size_t i = 0; i < infos.size(); ++i) {
      infos[i].index = i;
      s->by_id.emplace(infos[i].id, i);
    }
    s->infos = std::move(infos);
    s->items = std::move(items);
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot_ = std::move(s);
  }

  // A copy of the item of `sample` (so a later enumerate() cannot pull it away); `enumerate`
  // fills the table when nothing has been enumerated yet.
  Item find(const SampleInfo& sample, const std::function<void()>& enumerate) {
    auto s = current();
    if (!s) {
      std::lock_guard<std::mutex> once(enumerate_mutex_);  // one lazy enumerate, not one per thread
      s = current();
      if (!s) enumerate();
      s = current();
    }
    auto it = s->by_id.find(sample.id);
    if (it == s->by_id.end()) throw data_error("no sample '" + sample.id + "' in this source").sample(sample.id);
    return s->items[it->second];
  }

 private:
  std::shared_ptr<const Snapshot> current() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return snapshot_;
  }
  mutable std::mutex mutex_;
  std::mutex enumerate_mutex_;
  std::shared_ptr<const Snapshot> snapshot_;
};

}  // namespace homesight::io
