// report: one self-contained HTML page about a run or a sweep directory (docs/report.md).
#include <chrono>
#include <iostream>

#include "cli.h"
#include "report/report.h"

namespace homesight::cli {

int cmd_report(Args& args, const std::vector<std::string>&) {
  if (args.help()) {
    std::cout << "usage: homesight report RUN_OR_SWEEP_DIR [--out FILE] [--points]\n"
                 "Writes a self-contained HTML report (inline SVG plots, embedded pictures, no script, no network):\n"
                 "  a run directory:   the pipeline graph, recognition / segmentation measures and tables,\n"
                 "                     precision-recall curves, confusion heat maps, the semantic map and other\n"
                 "                     pictures, every node's results, per-node timings, failed samples\n"
                 "  a sweep directory: what was swept, the table, a chart per varying measure, the points\n"
                 "  --out FILE   where to write it (default DIR/report.html)\n"
                 "  --points     sweep: also write points/<id>/report.html for every finished point (linked)\n"
                 "Exit 0 ok; 2 when DIR is not a run or sweep directory; 1 when a file is unreadable or malformed.\n";
    return kExitOk;
  }
  std::string out;
  args.option("--out", out);
  report::Options options;
  options.point_reports = args.flag("--points");
  const auto pos = args.positional();
  if (pos.size() != 1) throw config_error("homesight report takes one run or sweep directory (see --help)");
  const std::string dir = pos[0];
  if (out.empty()) out = dir + "/report.html";
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> warnings;
  const report::DirKind kind = report::write_report(dir, out, options, warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "homesight: report of " << (kind == report::DirKind::Run ? "run" : "sweep") << " " << dir
            << " written to " << out << " (" << int(ms + 0.5) << " ms)\n";
  std::cout << out << "\n";
  return kExitOk;
}

}  // namespace homesight::cli
