// tactus: the host command line.
//
//   tactus contact [--solver paper|wrench|fusion] [--rpy R,P,Y] [--min-force N] [--out FILE]
//   LOG.csv tactus explore [--object NAME|FILE] [--out DIR] [--seed N] ... tactus --help |
//   --version
//
// Exit codes: 0 done; 1 done, but some contacts were flagged (off the tip, inconsistent,
// outside the friction cone); 2 bad usage or bad input (one message naming the file and line).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "host/commands.h"
#include "host/contact_log.h"

namespace {

constexpr const char* kUsage =
    "usage: tactus contact [--solver paper|wrench|fusion] [--rpy R,P,Y] [--min-force N] [--out "
    "FILE] LOG.csv\n"
    "       tactus explore [--object NAME|FILE] [--out DIR] [--seed N] (tactus explore --help)\n"
    "       tactus object NAME|PROFILE.csv --stl FILE [--segments N]\n"
    "       tactus replay RUN_DIR [--out DIR] (tactus replay --help)\n"
    "       tactus verify [--friction MU,...] [--out DIR] (tactus verify --help)\n"
    "       tactus report RUN_DIR [--out DIR] (tactus report --help)\n"
    "       tactus calibrate [--poses N] [--save FILE] (tactus calibrate --help)\n"
    "       tactus teleop [--stylus FILE.csv] [--out DIR] (tactus teleop --help)\n"
    "       tactus config --dump\n"
    "       tactus --help | --version\n"
    "Every command also takes --config FILE (TOML: every parameter; tactus config --dump\n"
    "prints them with their defaults) and --set section.key=VALUE, applied in order before\n"
    "the command's own options.\n"
    "\n"
    "contact  turns a log in the paper's record format (CSV: timestamp_s, x_mm, y_mm, z_mm of the\n"
    "         sensor origin, Fx, Fy, Fz in N, Tx, Ty, Tz in N*m; a header line is allowed) into\n"
    "         contact points on the object in the world frame (mm), one CSV row per sample whose\n"
    "         force exceeds --min-force (default 0.3 N), with the tip normal, the normal and\n"
    "         tangential force and the solver's status.\n"
    "  --solver   paper (the paper's rule), wrench (line of action), fusion (default: maximum\n"
    "             likelihood, told the sliding direction from the logged motion)\n"
    "  --rpy      the sensor frame's constant orientation in the world, degrees (default 180,0,0:\n"
    "             the tool pointing down)\n"
    "  --out      write the contacts here instead of standard output\n"
    "Exit: 0 done, 1 done with flagged contacts, 2 bad usage or input.\n";

int Fail(const std::string& message) {
  std::cerr << "tactus: " << message << "\n";
  return 2;
}

bool ParseDouble(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(value);
}

int Config(int argc, char** argv, const tactus::host::HostConfig& config) {
  if (argc == 3 && std::string(argv[2]) == "--dump") {
    std::cout << tactus::host::DumpConfig(config);
    return 0;
  }
  return Fail("usage: tactus [--config FILE] [--set K=V] config --dump");
}

int Contact(int argc, char** argv) {
  tactus::host::ContactLogOptions options;
  std::string out_path, log_path;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&](std::string& v) {
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--solver") {
      if (!next(v)) return Fail("--solver needs a value (paper, wrench or fusion)");
      if (v == "paper")
        options.solver = tactus::host::SolverChoice::kPaper;
      else if (v == "wrench")
        options.solver = tactus::host::SolverChoice::kWrench;
      else if (v == "fusion")
        options.solver = tactus::host::SolverChoice::kFusion;
      else
        return Fail("unknown solver '" + v + "' (paper, wrench or fusion)");
    } else if (a == "--rpy") {
      if (!next(v)) return Fail("--rpy needs R,P,Y in degrees");
      std::stringstream ss(v);
      std::string part;
      int k = 0;
      while (std::getline(ss, part, ',')) {
        double d = 0.0;
        if (k >= 3 || !ParseDouble(part, d))
          return Fail("--rpy wants three numbers R,P,Y, not '" + v + "'");
        options.rpy_deg(k++) = d;
      }
      if (k != 3) return Fail("--rpy wants three numbers R,P,Y, not '" + v + "'");
    } else if (a == "--min-force") {
      if (!next(v) || !ParseDouble(v, options.min_force_n) || options.min_force_n <= 0.0) {
        return Fail("--min-force wants a positive number of newtons");
      }
    } else if (a == "--out") {
      if (!next(out_path)) return Fail("--out needs a file name");
    } else if (!a.empty() && a[0] == '-') {
      return Fail("unknown option '" + a + "'\n" + kUsage);
    } else if (log_path.empty()) {
      log_path = a;
    } else {
      return Fail("one log file at a time");
    }
  }
  if (log_path.empty()) return Fail(std::string("contact needs a log file\n") + kUsage);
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

}  // namespace

int main(int argc, char** argv) {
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
  return Fail("unknown command '" + command + "'\n" + kUsage);
}
