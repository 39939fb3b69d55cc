// tactus report: the run's report again from its folder (docs/host.md).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "host/cli_args.h"
#include "host/commands.h"
#include "host/report/report.h"

namespace tactus::host {

const char* const kReportHelp =
    "Writes report.html (summary, metrics, plots and an interactive 3-D view of the points and "
    "the mesh; three.js is inside the page, so it works offline) and the plots as SVG "
    "(top_view.svg, radius_profile.svg, force_state.svg) from a run folder with its model "
    "(tactus explore or tactus replay made it). All or none. Exit: 0 written, 2 bad usage or "
    "input (one line naming the file and problem).";

int ReportCommand(int argc, char** argv) {
  std::string run_dir, out_dir, object;
  CLI::App app{kReportHelp, "tactus report"};
  app.add_option("RUN_DIR", run_dir, "the run folder")->required();
  app.add_option("--out", out_dir, "where to write (default: RUN_DIR)");
  app.add_option("--object", object,
                 "the true object for the radius profile instead of "
                 "summary.json's");
  if (const int rc = cli::Parse(app, argc, argv, "report"); rc >= 0) return rc;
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
