#pragma once
// What every segmentation node shares: reading the frame, timing itself, collecting warnings
// for the run report (thread-safe: the nodes are reentrant).
#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "algorithms/cloud_view.h"
#include "algorithms/plane_fit.h"
#include "homesight/node.h"
#include "homesight/types/frame.h"
#include "homesight/types/geometry.h"
#include "homesight/types/timing.h"

namespace homesight::seg {

// The frame on `port`, refusing one without a cloud (an empty cloud is fine).
const Frame& frame_input(const ProcessContext& ctx, const std::string& port = "frame");

// Wall time of one process() call, emitted on the node's `timing` port.
class StopWatch {
 public:
  StopWatch() : t0_(std::chrono::steady_clock::now()) {}
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
  }
  void emit(ProcessContext& ctx) const { ctx.out<Timing>("timing", Timing{ctx.node(), ms()}); }

 private:
  std::chrono::steady_clock::time_point t0_;
};

void declare_timing_output(Contract& c);

// Warnings by message, with how many samples raised each and the first of them, and counters.
// process() writes its sample's share into ctx.report() (the executor keeps it with cached
// outputs); add_to_report() hands each share back in sample order, and absorb() counts it.
// Thread-safe: the nodes are reentrant.
class WarningLog {
 public:
  // In process(): this sample's share.
  void add(ProcessContext& ctx, const std::string& message) const;
  void add_all(ProcessContext& ctx, const std::vector<std::string>& messages) const {
    for (const auto& m : messages) add(ctx, m);
  }
  void count_frame(ProcessContext& ctx) const { count(ctx, "frames"); }
  void count(ProcessContext& ctx, const std::string& counter) const;
  // In add_to_report(): a share made by the calls above.
  void absorb(const SampleInfo& sample, const Json& share);
  void clear();
  std::size_t counter(const std::string& name) const;
  // {"frames": n, "warnings": [{"message", "samples", "first_sample"}]}
  Json report() const;

 private:
  struct Entry {
    std::size_t samples = 0;
    std::string first;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  std::map<std::string, std::size_t> counters_;
};

inline Plane to_plane(const PlaneCoefficients& c, bool valid) {
  Plane p;
  p.coefficients = c;
  p.valid = valid;
  return p;
}

// The indices on `port` as an ascending, duplicate-free list within the view — refusing anything
// else with a message naming the node and port, so a miswired chain fails clearly. Points without
// finite coordinates are left out (the stages assume measured points).
std::vector<int> checked_indices(const ProcessContext& ctx, const std::string& port, const CloudView& view);

}  // namespace homesight::seg
