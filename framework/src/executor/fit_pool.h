#pragma once
// The end of a fit wave (docs/architecture.md, "Fit phase and fit waves"): the nodes of a wave
// do not read one another, so their fit_finish() calls may run side by side, while what follows
// each (its state, report and cache entry) stays on the calling thread in graph order.
#include <cstddef>
#include <functional>

namespace homesight::exec {

// Calls fit(i) for every i in [0, count) on up to `threads` threads of its own, started in index
// order, and commit(i) on the calling thread in index order for every i whose fit returned, each
// as soon as it and every earlier one is done. After a fit or a commit throws no further fit
// starts; those running finish and are committed, then the exception of the lowest index is
// rethrown. With one thread (or one fit) it is fit(0), commit(0), fit(1), ... on the caller.
void fit_side_by_side(std::size_t count, std::size_t threads, const std::function<void(std::size_t)>& fit,
                      const std::function<void(std::size_t)>& commit);

}  // namespace homesight::exec
