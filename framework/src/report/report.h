#pragma once
// `homesight report DIR`: one self-contained HTML page about a run directory or a sweep
// directory (docs/report.md). Run: the pipeline graph, the measures, recognition and
// segmentation tables, precision–recall curves, confusion heat maps, the semantic map and other
// pictures, per-node timings, failed samples. Sweep: the table, a plot per measure, the points
// with links to their run directories (and their own reports).
#include <string>
#include <vector>

namespace homesight::report {

enum class DirKind { Run, Sweep };
// Run: has results.json; sweep: has sweep.json. Throws Error(Config) naming DIR otherwise.
DirKind dir_kind(const std::string& dir);

// The report of a run directory. Problems with optional files (profile.json, ...) are added to
// `warnings` and shown at the top of the page; a missing or malformed results.json throws
// Error(Data) naming the file.
std::string run_report(const std::string& run_dir, std::vector<std::string>& warnings);
// The report of a sweep directory; links point from `link_base` (the directory the report is
// written to) to the points' directories.
std::string sweep_report(const std::string& sweep_dir, const std::string& link_base,
                         std::vector<std::string>& warnings);

struct Options {
  bool point_reports = false;  // sweep: also write points/<id>/report.html for every finished point
};
// Writes the report of DIR to OUT (atomically, parent directories created); returns DIR's kind.
DirKind write_report(const std::string& dir, const std::string& out, const Options& options,
                     std::vector<std::string>& warnings);

}  // namespace homesight::report
