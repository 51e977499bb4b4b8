#pragma once
// Streams a source's samples through a pass: `threads` workers take samples in index order from
// a shared counter, with at most `window` samples between the oldest unfinished one and the
// newest started, and hand each result to `complete` strictly in index order. `enough` (may be
// null) ends the pass early without counting as an interruption: no new sample is started.
// `spacing`: the pass does real work on about one sample in `spacing` (a fit on every Nth
// sample; the others are claimed and skipped), and the window grows by that factor so that
// `threads` of the real ones are in flight, not one.
#include <atomic>
#include <functional>
#include <vector>

#include "executor/pass.h"

namespace homesight::exec {

struct StreamOutcome {
  std::size_t completed = 0;  // samples handed to `complete` (a prefix of the source)
  bool interrupted = false;   // the stop flag ended the pass early
};

// The sample at an index, or null past the last one; may block until it is there (a live source).
using SampleAtFn = std::function<const SampleInfo*(std::size_t index)>;
using EvaluateFn = std::function<void(std::size_t worker, const SampleInfo&, SampleResult&)>;
using CompleteFn = std::function<void(SampleResult&)>;

StreamOutcome stream_samples(const SampleAtFn& sample_at, std::size_t threads, const std::atomic<bool>* stop,
                             const std::atomic<bool>& abort, const EvaluateFn& evaluate, const CompleteFn& complete,
                             const std::atomic<bool>* enough = nullptr, std::size_t spacing = 1);

}  // namespace homesight::exec
