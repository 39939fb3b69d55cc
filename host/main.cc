// tactus: the host command line. Each command parses its own options with CLI11
// (host/cli_args.h); the global --config FILE and --set K=V are taken out first.
//
// Exit codes: 0 done; 1 done, but not all is well (the command's --help says what); 2 bad
// usage or bad input (one message naming the file and line).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "host/cli_args.h"
#include "host/commands.h"
#include "host/contact_log.h"

namespace {

constexpr const char* kUsage =
    "usage: tactus [--config FILE] [--set section.key=VALUE]... COMMAND [OPTIONS]\n"
    "\n"
    "commands (tactus COMMAND --help for each):\n"
    "  explore    the autonomous exploration on the simulated rig: the run folder, the model,\n"
    "             run.mcap (Foxglove) and report.html\n"
    "  replay     the model, its metrics and the report again from a saved run folder\n"
    "  report     the report again from a run folder with its model\n"
    "  export     a run's model mesh as STL, OBJ, PLY or glTF\n"
    "  verify     the paper's verification: a sphere pressed on the tip, then a sphere fit\n"
    "  calibrate  bias and tool gravity, saved to the configuration\n"
    "  teleop     the manual exploration with the (simulated) Phantom Omni\n"
    "  peer       the simulated rig as networked devices (MXT, CAN over UDP) in real time,\n"
    "             for tactus-fw: the loopback rig's far end\n"
    "  ati        the ATI F/T board's identity; its bit rate and base ID set on the board\n"
    "  contact    the paper's record (CSV) to world contact points\n"
    "  object     a rig object as a closed STL\n"
    "  config     --dump: every configuration key with its value\n"
    "\n"
    "--config FILE reads a TOML file over the defaults; --set section.key=VALUE sets one key;\n"
    "both apply in order before the command's own options. tactus --version prints the\n"
    "version. Exit: 0 done, 1 done but not all is well, 2 bad usage or input.\n";

constexpr const char* kContactHelp =
    "Turns a log in the paper's record format (CSV: timestamp_s, x_mm, y_mm, z_mm of the sensor "
    "origin, Fx, Fy, Fz in N, Tx, Ty, Tz in N*m; a header line is allowed) into contact points "
    "on the object in the world frame (mm), one CSV row per sample whose force exceeds "
    "--min-force, with the tip normal, the normal and tangential force and the solver's status. "
    "Exit: 0 done, 1 done with flagged contacts, 2 bad usage or input.";

int Fail(const std::string& message) {
  std::cerr << "tactus: " << message << "\n";
  return 2;
}

int Config(int argc, char** argv, const tactus::host::HostConfig& config) {
  bool dump = false;
  CLI::App app{
      "Prints the configuration (the defaults, then --config FILE and --set K=V) as "
      "TOML, every key with its meaning: a complete file to edit.",
      "tactus config"};
  app.add_flag("--dump", dump, "print it")->required();
  if (const int rc = tactus::host::cli::Parse(app, argc, argv, "config"); rc >= 0) return rc;
  std::cout << tactus::host::DumpConfig(config);
  return 0;
}

int Contact(int argc, char** argv) {
  tactus::host::ContactLogOptions options;
  std::string out_path, log_path, solver = "fusion", rpy;
  CLI::App app{kContactHelp, "tactus contact"};
  app.add_option("LOG", log_path, "the log (CSV)")->required();
  app.add_option("--solver", solver,
                 "paper (the paper's rule), wrench (line of action) or fusion (maximum "
                 "likelihood, told the sliding direction from the logged motion)")
      ->capture_default_str();
  app.add_option("--rpy", rpy,
                 "R,P,Y: the sensor frame's constant orientation in the world, degrees "
                 "(default 180,0,0: the tool pointing down)");
  app.add_option("--min-force", options.min_force_n, "rows below this force are not contacts, N")
      ->capture_default_str();
  app.add_option("--out", out_path, "write the contacts here instead of standard output");
  if (const int rc = tactus::host::cli::Parse(app, argc, argv, "contact"); rc >= 0) return rc;
  if (solver == "paper") {
    options.solver = tactus::host::SolverChoice::kPaper;
  } else if (solver == "wrench") {
    options.solver = tactus::host::SolverChoice::kWrench;
  } else if (solver == "fusion") {
    options.solver = tactus::host::SolverChoice::kFusion;
  } else {
    return Fail("unknown solver '" + solver + "' (paper, wrench or fusion)");
  }
  if (!rpy.empty()) {
    std::vector<double> v;
    if (!tactus::host::cli::ParseDoubles(rpy, v) || v.size() != 3)
      return Fail("--rpy wants three numbers R,P,Y, not '" + rpy + "'");
    options.rpy_deg = tactus::Vec3(v[0], v[1], v[2]);
  }
  if (!(options.min_force_n > 0.0) || !std::isfinite(options.min_force_n))
    return Fail("--min-force wants a positive number of newtons");
  std::ifstream in(log_path);
  if (!in) return Fail("cannot open '" + log_path + "'");
  // Written to memory first: nothing half-written on bad input.
  std::ostringstream result;
  tactus::host::ContactLogSummary summary;
  const std::string problem =
      tactus::host::ConvertContactLog(in, log_path, options, result, summary);
  if (!problem.empty()) return Fail(problem);
  if (out_path.empty()) {
    std::cout << result.str();
  } else {
    std::ofstream out(out_path);
    if (!(out << result.str())) return Fail("cannot write '" + out_path + "'");
  }
  std::cerr << "tactus: " << summary.rows << " rows, " << summary.contacts << " contacts, "
            << summary.flagged << " flagged\n";
  return summary.flagged > 0 ? 1 : 0;
}

int Run(int argc, char** argv) {
  tactus::host::HostConfig config;
  const std::string bad_config = tactus::host::ApplyGlobalOptions(argc, argv, config);
  if (!bad_config.empty()) return Fail(bad_config);
  if (argc < 2) return Fail(std::string("no command\n") + kUsage);
  const std::string command = argv[1];
  if (command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "tactus 0.1.0\n";
    return 0;
  }
  if (command == "contact") return Contact(argc, argv);
  if (command == "explore") return tactus::host::ExploreCommand(argc, argv, config);
  if (command == "config") return Config(argc, argv, config);
  if (command == "object") return tactus::host::ObjectCommand(argc, argv);
  if (command == "replay") return tactus::host::ReplayCommand(argc, argv, config);
  if (command == "verify") return tactus::host::VerifyCommand(argc, argv, config);
  if (command == "report") return tactus::host::ReportCommand(argc, argv);
  if (command == "calibrate") return tactus::host::CalibrateCommand(argc, argv, config);
  if (command == "teleop") return tactus::host::TeleopCommand(argc, argv, config);
  if (command == "ati") return tactus::host::AtiCommand(argc, argv, config);
  if (command == "peer") return tactus::host::PeerCommand(argc, argv, config);
  if (command == "export") return tactus::host::ExportCommand(argc, argv);
  return Fail("unknown command '" + command + "'\n" + kUsage);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {  // a library's surprise, never a crash
    std::cerr << "tactus: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "tactus: internal error\n";
  }
  return 2;
}
