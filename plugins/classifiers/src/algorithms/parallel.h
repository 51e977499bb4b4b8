#pragma once
// Deterministic parallelism for training: the work is cut into a fixed set of independent tasks
// (chunks of a batch, objects of a training set) whose results are combined in task order by
// the caller, so the answer never depends on how many threads ran them.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace homesight::classifiers {

// Calls body(task) for every task in [0, tasks) on up to `threads` threads (the calling thread
// included). The first exception thrown by a task is rethrown here once every thread stopped.
template <class Body>
void parallel_for(std::size_t tasks, int threads, Body&& body) {
  const std::size_t workers = std::min<std::size_t>(tasks, static_cast<std::size_t>(std::max(1, threads)));
  if (workers <= 1) {
    for (std::size_t t = 0; t < tasks; ++t) body(t);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t t; (t = next.fetch_add(1)) < tasks;) {
      try {
        body(t);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next.store(tasks);  // stop handing out tasks
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace homesight::classifiers
