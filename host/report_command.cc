// tactus report: the run's report again from its folder (docs/host.md).
#include <iostream>
#include <string>

#include "host/commands.h"
#include "host/report/report.h"

namespace tactus::host {

const char* const kReportUsage =
    "usage: tactus report RUN_DIR [--out DIR] [--object NAME|FILE]\n"
    "\n"
    "report   writes report.html (summary, metrics, plots and an interactive 3-D view of the\n"
    "         points and the mesh; three.js is inside the page, so it works offline) and the\n"
    "         plots as SVG (top_view.svg, radius_profile.svg, force_state.svg) from a run\n"
    "         folder with its model (tactus explore or tactus replay made it). All or none.\n"
    "  --out     where to write (default: RUN_DIR)\n"
    "  --object  the true object for the radius profile instead of summary.json's\n"
    "Exit: 0 written, 2 bad usage or input (one line naming the file and problem).\n";

int ReportCommand(int argc, char** argv) {
  std::string run_dir, out_dir, object;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kReportUsage;
      return 0;
    } else if (a == "--out" || a == "--object") {
      if (i + 1 >= argc || std::string(argv[i + 1]).empty()) {
        std::cerr << "tactus report: " << a << " needs a value\n";
        return 2;
      }
      (a == "--out" ? out_dir : object) = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "tactus report: unknown option '" << a << "'\n" << kReportUsage;
      return 2;
    } else if (run_dir.empty()) {
      run_dir = a;
    } else {
      std::cerr << "tactus report: one run folder at a time\n";
      return 2;
    }
  }
  if (run_dir.empty()) {
    std::cerr << "tactus report: report needs a run folder\n" << kReportUsage;
    return 2;
  }
  if (out_dir.empty()) out_dir = run_dir;
  const std::string problem = report::WriteReport(run_dir, out_dir, object);
  if (!problem.empty()) {
    std::cerr << "tactus report: " << problem << "\n";
    return 2;
  }
  std::cerr << "tactus report: " << out_dir << "/report.html\n";
  return 0;
}

}  // namespace tactus::host
