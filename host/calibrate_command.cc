// tactus calibrate: bias and tool gravity on the simulated rig, saved to the configuration.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "host/calibrate.h"
#include "host/cli_args.h"
#include "host/commands.h"
#include "host/run_folder.h"

namespace tactus::host {

const char* const kCalibrateHelp =
    "Moves the tool through N orientations (tilted 0, 30 and 60 degrees from tool-down, turned "
    "about the vertical), holds each still, touching nothing, and fits the mass below the "
    "sensor, its centre of mass and the sensor's six offsets (10 parameters, weighted least "
    "squares). Prints each with its standard error and the simulated truth, and writes the "
    "whole configuration with [calibration] filled in (valid = true) to FILE, which `tactus "
    "--config FILE explore` then uses. Exit: 0 calibrated and saved, 1 the poses did not "
    "determine the tool, 2 bad usage.";

namespace {

int Fail(const std::string& message) { return cli::Fail("calibrate", message); }

}  // namespace

int CalibrateCommand(int argc, char** argv, const HostConfig& config) {
  CalibrateOptions options;
  options.seed = config.explore.seed;
  options.robot = config.settings.robot;
  options.poses = static_cast<int>(config.calibrate.poses);
  std::string save = config.calibrate.save;
  bool no_drift = false;
  CLI::App app{kCalibrateHelp, "tactus calibrate"};
  app.add_option("--poses", options.poses, "orientations")
      ->capture_default_str()
      ->check(CLI::Range(4, 200));
  app.add_option("--seed", options.seed, "noise seed (default: the configuration's explore.seed)")
      ->capture_default_str();
  app.add_flag("--no-drift", no_drift, "a sensor without drift");
  app.add_option("--save", save, "the configuration file to write")->capture_default_str();
  if (const int rc = cli::Parse(app, argc, argv, "calibrate"); rc >= 0) return rc;
  if (no_drift) options.drift = false;
  if (save.empty()) return Fail("--save needs a file");
  CalibrateResult r;
  const std::string problem = RunCalibration(options, r);
  if (!problem.empty()) {
    std::cerr << "tactus calibrate: " << problem << "\n";
    return 1;
  }
  const auto se = r.fit.StandardErrors();
  const contact::ToolGravity& g = r.fit.gravity;
  const Vec3 com = g.CentreOfMass(), true_com = r.truth.CentreOfMass();
  char line[200];
  std::cout << "parameter            estimate      std error     truth\n";
  std::snprintf(line, sizeof line, "mass_kg              %-12.6f  %-12.6f  %.6f\n", g.mass, se(0),
                r.truth.mass);
  std::cout << line;
  const char* axes = "xyz";
  for (int k = 0; k < 3; ++k) {
    const double se_com = g.mass > 0.0 ? se(1 + k) / g.mass * 1e3 : 0.0;
    std::snprintf(line, sizeof line, "com_%c_mm             %-12.4f  %-12.4f  %.4f\n", axes[k],
                  com(k) * 1e3, se_com, true_com(k) * 1e3);
    std::cout << line;
  }
  for (int k = 0; k < 3; ++k) {
    std::snprintf(line, sizeof line, "force_offset_%c_n     %-12.6f  %-12.6f  %.6f\n", axes[k],
                  g.force_offset(k), se(4 + k), r.truth.force_offset(k));
    std::cout << line;
  }
  for (int k = 0; k < 3; ++k) {
    std::snprintf(line, sizeof line, "torque_offset_%c_nm   %-12.7f  %-12.7f  %.7f\n", axes[k],
                  g.torque_offset(k), se(7 + k), r.truth.torque_offset(k));
    std::cout << line;
  }
  std::snprintf(line, sizeof line, "poses %d, condition %.1f, chi2/dof %.2f, robot time %.1f s\n",
                r.poses_used, r.fit.condition, r.fit.chi2_per_dof, r.robot_time_s);
  std::cout << line;

  HostConfig saved = config;
  config::Calibration& saved_calibration = saved.settings.calibration;
  saved_calibration.valid = true;
  saved_calibration.tool_mass_kg = g.mass;
  saved_calibration.tool_centre_of_mass = com;
  saved_calibration.force_offset = g.force_offset;
  saved_calibration.torque_offset = g.torque_offset;
  saved_calibration.poses = static_cast<std::uint32_t>(r.poses_used);
  // Beside its name, then renamed: a failed write leaves the old file whole.
  const std::string dir =
      save.find('/') == std::string::npos ? "." : save.substr(0, save.rfind('/'));
  const std::string name = save.substr(save.rfind('/') + 1);
  const std::string written = WriteFilesAtomically(dir, {{name, DumpConfig(saved)}});
  if (!written.empty()) return Fail(written);
  std::cerr << "tactus calibrate: saved to " << save << "\n";
  return 0;
}

}  // namespace tactus::host
