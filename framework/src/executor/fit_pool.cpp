#include "executor/fit_pool.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace homesight::exec {

namespace {
// What f() threw, or null.
std::exception_ptr caught(const std::function<void(std::size_t)>& f, std::size_t i) {
  try {
    f(i);
  } catch (...) {
    return std::current_exception();
  }
  return nullptr;
}
}  // namespace

void fit_side_by_side(std::size_t count, std::size_t threads, const std::function<void(std::size_t)>& fit,
                      const std::function<void(std::size_t)>& commit) {
  const std::size_t workers = std::min(count, threads);
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      fit(i);
      commit(i);
    }
    return;
  }
  enum class Fit : char { waiting, done, failed };
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<Fit> state(count, Fit::waiting);
  std::vector<std::exception_ptr> failure(count);
  std::size_t next = 0;  // fits below it have started
  bool stop = false;
  auto work = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stop && next < count) {
      const std::size_t i = next++;
      lock.unlock();
      const std::exception_ptr e = caught(fit, i);
      lock.lock();
      state[i] = e ? Fit::failed : Fit::done;
      if (e) failure[i] = e, stop = true;
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
  {
    std::unique_lock<std::mutex> lock(mutex);
    for (std::size_t i = 0; i < count; ++i) {
      // Fits start in index order: once stopped, none at or past `next` ever will.
      changed.wait(lock, [&] { return state[i] != Fit::waiting || (stop && i >= next); });
      if (state[i] == Fit::waiting) break;
      if (state[i] == Fit::failed) continue;
      lock.unlock();
      const std::exception_ptr e = caught(commit, i);
      lock.lock();
      if (e) failure[i] = e, stop = true;
    }
  }
  for (auto& t : pool) t.join();
  for (const auto& e : failure)
    if (e) std::rethrow_exception(e);
}

}  // namespace homesight::exec
