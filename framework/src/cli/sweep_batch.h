#pragma once
// Running the points of a sweep as one plan (docs/sweeps.md, "Shared stages are computed once").
// Points whose sources and settings are the same are a *batch*: their graphs are merged into one,
// in which a node that two points configure alike (same type, parameters, cache setting and
// merged inputs) is one node. One run of the merged graph then renders each frame once, fits each
// distinct trainable node once in one pass over the training set, and forks only below the
// stages the points share. Each point's run directory is then cut out of the batch's run.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/runtime/executor.h"
#include "homesight/runtime/graph.h"
#include "homesight/runtime/sweep.h"

namespace homesight::cli {

struct SweepBatch {
  std::vector<std::size_t> points;  // sweep point indices, in sweep order
  Graph graph;                      // the merged graph: every distinct node once, in a topological order
  // Per batch point (same order as `points`): its node and source names -> the merged graph's.
  std::vector<std::map<std::string, std::string>> names;
  // Merged node or source name -> position in `points` of the first point that uses it: the
  // point whose profile counts that node's calls (the others show 0 and say where it ran).
  std::map<std::string, std::size_t> owner;
  std::string id;  // "b<first point>-<hash of the points>" (shared fits: "f..."): DIR/batches/<id>
};

// What points of one batch have in common: every source (they run as one plan), or only the
// fit source (their trainable nodes are fitted as one plan, `RunOptions::fit_only`).
enum class BatchBy { Sources, FitSource };

// Groups `pending` (indices into `graphs`, in sweep order) into batches: points with equal
// sources (types and parameters; with FitSource only the fit source) and settings go together,
// in order of their first point. Point ids must be unique across `points`.
std::vector<SweepBatch> make_batches(const std::vector<Graph>& graphs, const std::vector<SweepPoint>& points,
                                     const std::vector<std::size_t>& pending, BatchBy by = BatchBy::Sources);

// After `summary` = run(batch.graph) into `batch_dir`: writes point `k`'s (a position in
// batch.points) run directory `point_dir` — config.resolved.yaml, plugins.json, results.json,
// profile.json, errors.json, state/, artifacts/ under the point's own node names — and fills
// `record` (point.json's status, samples, failed, nodes).
void write_batch_point(const SweepBatch& batch, std::size_t k, const Graph& point_graph,
                       const std::vector<SweepPoint>& points, const std::string& batch_dir, const RunSummary& summary,
                       const std::string& point_dir, Json& record);

}  // namespace homesight::cli
