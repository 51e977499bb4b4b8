#pragma once
// Parameter sweeps (docs/sweeps.md): `--grid NODE.PARAM=v1,v2,...` axes multiply, `--zip` axes
// advance together; each point is a set of `--set` overrides on one pipeline. Points are
// numbered in a fixed order (first axis slowest, zipped axes last), so a shard `i/N` is the same
// points on every machine, and the table of a sweep is the same however it was split.
#include <cstddef>
#include <string>
#include <vector>

#include "homesight/json.h"
#include "homesight/runtime/graph.h"

namespace homesight {

// One axis as given on the command line: `--grid NODE.PARAM=v1,v2,...` (or --zip).
struct SweepAxis {
  std::string option;  // "--grid a.x=1,2" as written, for diagnostics
  // "a.x": a node or source name, a dot, a parameter name; or several joined by '+'
  // ("a.x+b.y"), all set to the axis's value at each point (one axis, not a product).
  std::string target;
  std::vector<std::string> values;  // YAML texts, split at top-level commas
  bool zip = false;
};

struct SweepPoint {
  std::size_t index = 0;                                         // 0-based, in sweep order
  std::vector<std::pair<std::string, std::string>> assignments;  // target -> YAML value, axis order
  std::string id;  // "p0003-1a2b3c4d": index and a hash of the assignments (the point's directory)
  std::vector<std::string> sets() const;  // as --set options: "a.x=1"
  Json params_json() const;               // {"a.x": value} with values parsed as YAML
};

struct SweepSpec {
  std::vector<SweepAxis> axes;               // grid axes in option order, then the zip axes
  std::vector<std::string> targets() const;  // every axis's target, in axis order (table columns)
};

// Parses --grid / --zip options. Throws ConfigErrors (located at the option) for a malformed
// option, an empty value list, a target given twice, zip axes of different lengths.
SweepSpec parse_sweep(const std::vector<std::string>& grid, const std::vector<std::string>& zip);

// Every point: the Cartesian product of the grid axes (the first slowest) times the zipped
// axes (which advance together, innermost). No axes at all is one point with no assignments.
std::vector<SweepPoint> expand_sweep(const SweepSpec& spec);

// The parameters an axis target names: "a.x+b.y" -> "a.x", "b.y".
std::vector<std::string> split_targets(const std::string& target);

// Splits a YAML list of values at top-level commas: "1,[2,3],'a,b'" -> "1", "[2,3]", "'a,b'".
std::vector<std::string> split_sweep_values(const std::string& text);

// The points of shard `shard` (0-based) of `count`: a contiguous block, so points that share
// their first axes (and so their cached stages) stay together. Sizes differ by at most one.
std::vector<std::size_t> shard_points(std::size_t points, std::size_t shard, std::size_t count);
// Parses "i/N" (0 <= i < N); throws a config error naming the option otherwise.
void parse_shard(const std::string& text, std::size_t& shard, std::size_t& count);

// Loads (parses, resolves, validates) the pipeline once per point with the point's overrides
// added after `base.sets`. Every diagnostic of every point is collected; an error that comes
// from an axis is reported at the --grid/--zip option (once, however many points repeat it).
// Throws ConfigErrors when any point is invalid; nothing has run then.
std::vector<Graph> load_sweep_graphs(const std::string& path, const Registry& registry, const LoadOptions& base,
                                     const SweepSpec& spec, const std::vector<SweepPoint>& points);

// A sweep's table: one row per point (in point order), columns `point`, the axis targets,
// `status`, then the measures. `results[k]` is point k's results.json (null: no result).
struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // cells as text
};
// Measures: `samples`, `failed`, then every number, bool or null in `nodes.<node>` at depth 1 or 2
// (`node.key`, `node.key.sub`), arrays and timings (keys `*_ms`, `ms_*`, `*seconds`, `*_s`) left
// out, in first-appearance order over the points. `measures`, when not empty, are the measure
// columns instead, in that order: `node.key[.sub...]` (any depth, timings too), `samples`,
// `failed`, or a bare node name for all of that node's default measures.
SweepTable sweep_table(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::vector<Json>& results,
                       const std::vector<std::string>& statuses, const std::vector<std::string>& measures = {});
std::string table_csv(const SweepTable& t);
std::string table_markdown(const SweepTable& t);

// The sweep's identity (pipeline text aside): axes and points, written to sweep.json so shards
// and re-runs can check they belong to the same sweep.
Json sweep_manifest(const std::string& pipeline, const SweepSpec& spec, const std::vector<SweepPoint>& points);

}  // namespace homesight
