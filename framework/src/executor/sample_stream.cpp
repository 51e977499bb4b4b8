#include "executor/sample_stream.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

namespace homesight::exec {

namespace {

bool stopped(const std::atomic<bool>* stop) { return stop && stop->load(std::memory_order_relaxed); }

// Puts results back in index order and bounds how far workers run ahead. One worker at a time
// hands results to `complete`, outside the lock: a worker whose result waits for the one being
// delivered (a fit's fit_sample() calls, a run's reports) queues it and takes its next sample.
class Reorderer {
 public:
  Reorderer(std::size_t window, const CompleteFn& complete) : window_(window), complete_(complete) {}

  void wait_for_room(std::size_t index) {
    std::unique_lock<std::mutex> lock(mutex_);
    room_.wait(lock, [&] { return index < done_ + window_; });
  }

  void finish(SampleResult& r) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t index = r.index;
    pending_.emplace(index, std::move(r));
    if (delivering_ || index != done_) return;  // the deliverer, or a later finish, takes it
    delivering_ = true;
    while (!pending_.empty() && pending_.begin()->first == done_) {
      SampleResult next = std::move(pending_.begin()->second);
      pending_.erase(pending_.begin());
      const bool skip = bool(error_);
      lock.unlock();
      std::exception_ptr e;
      if (!skip) {
        try {
          complete_(next);
        } catch (...) {
          e = std::current_exception();
        }
      }
      lock.lock();
      if (e && !error_) error_ = e;
      ++done_;
      room_.notify_all();
    }
    delivering_ = false;
  }

  std::size_t done() {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_;
  }
  // The first exception `complete` threw (it is not allowed to escape a worker).
  std::exception_ptr error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

 private:
  std::size_t window_;
  const CompleteFn& complete_;
  std::mutex mutex_;
  std::condition_variable room_;
  std::size_t done_ = 0;
  bool delivering_ = false;
  std::map<std::size_t, SampleResult> pending_;
  std::exception_ptr error_;
};

}  // namespace

StreamOutcome stream_samples(const SampleAtFn& sample_at, std::size_t threads, const std::atomic<bool>* stop,
                             const std::atomic<bool>& abort, const EvaluateFn& evaluate, const CompleteFn& complete,
                             const std::atomic<bool>* enough, std::size_t spacing) {
  StreamOutcome outcome;
  if (threads <= 1) {
    SampleResult r;
    for (std::size_t i = 0;; ++i) {
      if (stopped(stop)) {
        outcome.interrupted = true;
        break;
      }
      if (abort.load() || stopped(enough)) break;
      const SampleInfo* sample = sample_at(i);
      if (!sample) break;
      r = SampleResult();
      evaluate(0, *sample, r);
      complete(r);
      ++outcome.completed;
    }
    return outcome;
  }

  Reorderer order(4 * threads * std::max<std::size_t>(spacing, 1), complete);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> interrupted{false}, exhausted{false};
  std::exception_ptr worker_error;
  std::mutex error_mutex;
  auto work = [&](std::size_t worker) {
    SampleResult r;
    for (;;) {
      // Check before claiming: a claimed sample is always finished, so ordered gates and the
      // reorder buffer never wait for a sample nobody will deliver.
      if (stopped(stop)) {
        interrupted = true;
        return;
      }
      if (abort.load() || stopped(enough)) return;
      const std::size_t i = next.fetch_add(1);
      order.wait_for_room(i);
      // Past the last sample no index is delivered: the reorderer and the ordered gates only
      // wait for indices below the first missing one, and every one of those is claimed.
      const SampleInfo* sample = sample_at(i);
      if (!sample) {
        exhausted = true;
        return;
      }
      r = SampleResult();
      try {
        evaluate(worker, *sample, r);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!worker_error) worker_error = std::current_exception();
        r = SampleResult();
        r.index = i;
      }
      order.finish(r);
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < threads; ++w) pool.emplace_back(work, w);
  for (auto& t : pool) t.join();
  if (worker_error) std::rethrow_exception(worker_error);
  if (auto e = order.error()) std::rethrow_exception(e);
  outcome.completed = order.done();
  outcome.interrupted = interrupted && !exhausted && !stopped(enough);
  return outcome;
}

}  // namespace homesight::exec
