// Which kind of directory a report is about, and writing the report file (report.h).
#include "report.h"

#include <filesystem>

#include "executor/files.h"
#include "homesight/error.h"
#include "inputs.h"

namespace fs = std::filesystem;

namespace homesight::report {

DirKind dir_kind(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw config_error("'" + dir + "' does not exist");
  if (!fs::is_directory(dir, ec))
    throw config_error("'" + dir + "' is not a directory (expected a run or sweep directory)");
  if (file_exists(dir + "/sweep.json")) return DirKind::Sweep;
  if (file_exists(dir + "/results.json")) return DirKind::Run;
  throw config_error("'" + dir +
                     "' is neither a run directory (no results.json) nor a sweep directory (no sweep.json)");
}

DirKind write_report(const std::string& dir, const std::string& out, const Options& options,
                     std::vector<std::string>& warnings) {
  const DirKind kind = dir_kind(dir);
  std::string html;
  if (kind == DirKind::Run) {
    html = run_report(dir, warnings);
  } else {
    if (options.point_reports) {
      std::error_code ec;
      for (auto it = fs::directory_iterator(dir + "/points", fs::directory_options::skip_permission_denied, ec);
           !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const std::string p = it->path().string();
        if (!file_exists(p + "/point.json") || !file_exists(p + "/results.json")) continue;
        std::vector<std::string> point_warnings;
        try {
          exec::write_file_atomic(p + "/report.html", run_report(p, point_warnings));
        } catch (const Error& e) {
          warnings.push_back(e.describe());
        }
      }
    }
    std::error_code ec;
    const fs::path parent = fs::absolute(out, ec).parent_path();
    html = sweep_report(dir, parent.string(), warnings);
  }
  exec::write_file_atomic(out, html);
  return kind;
}

}  // namespace homesight::report
