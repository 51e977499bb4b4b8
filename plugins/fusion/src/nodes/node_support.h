#pragma once
// Small helpers shared by the fusion plugin's node files.
#include <atomic>
#include <vector>

#include "algorithms/score_math.h"
#include "homesight/node.h"
#include "homesight/types/scores.h"

namespace homesight::fusion {

// Decisions counted over a run. process() puts its sample's counts into its report share
// (count), and add_to_report() adds each share (absorb), so a sample whose scores came from the
// cache counts too. Atomics: absorb and json may run beside each other.
struct DecisionCounts {
  std::atomic<std::size_t> segments{0}, decided{0}, ties{0}, unknown{0}, samples{0};
  static void count(ProcessContext& ctx, const ScoresList& out) {
    std::size_t d = 0, t = 0, u = 0;
    for (const Scores& s : out) {
      const Decision dec = decide(s);
      if (dec.kind == DecisionKind::Decided)
        ++d;
      else if (dec.kind == DecisionKind::Undecided)
        ++t;
      else
        ++u;
    }
    Json& j = ctx.report();
    j["samples"] = 1;
    j["segments"] = out.size();
    j["decided"] = d;
    j["ties"] = t;
    j["unknown"] = u;
  }
  void absorb(const Json& share) {
    samples += share.value("samples", std::size_t(0));
    segments += share.value("segments", std::size_t(0));
    decided += share.value("decided", std::size_t(0));
    ties += share.value("ties", std::size_t(0));
    unknown += share.value("unknown", std::size_t(0));
  }
  void reset() { segments = decided = ties = unknown = samples = 0; }
  Json json() const {
    return Json{{"samples", samples.load()},
                {"segments", segments.load()},
                {"decided", decided.load()},
                {"ties", ties.load()},
                {"unknown", unknown.load()}};
  }
};

// The ScoresList values wired to a `multiple` port.
inline std::vector<const ScoresList*> score_inputs(const ProcessContext& ctx, const std::string& port) {
  std::vector<const ScoresList*> out;
  for (const Value& v : ctx.inputs(port)) out.push_back(&v.get<ScoresList>());
  return out;
}

// Fuse segment by segment: f(vector of that segment's Scores, one per input).
template <class F>
ScoresList fuse_segments(const std::vector<const ScoresList*>& in, std::size_t n, F&& f) {
  ScoresList out;
  out.reserve(n);
  std::vector<const Scores*> seg(in.size());
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < in.size(); ++i) seg[i] = &(*in[i])[k];
    out.push_back(f(seg));
  }
  return out;
}

}  // namespace homesight::fusion
