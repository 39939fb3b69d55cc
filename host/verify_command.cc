// tactus verify: the paper's verification on the simulated rig (docs/host.md).
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "host/cli_args.h"
#include "host/commands.h"
#include "host/run_folder.h"
#include "host/verify.h"

namespace tactus::host {

const char* const kVerifyHelp =
    "The paper's section IV on the simulated rig: the fingertip held still, a 10 mm sphere "
    "pressed on it (1.6 N, rolling on at 2 deg/s so friction acts), one touch every 5 s along "
    "the paper's arc (-30 to 90 degrees) and along arcs over the whole hemisphere; each 0.25 s "
    "of a dwell gives a contact point from the mean wrench (zeroed before and after each "
    "touch); a sphere is fitted (algebraic start, then geometric least squares) for the "
    "paper's rule, the full-wrench solver and the fusion solver, and compared with the true "
    "tip. Writes verify.json and verify_points.csv. Defaults from the configuration's "
    "[verify] (tactus config --dump). Exit: 0 done (and, with --check, within bounds), 1 "
    "outside the bounds, 2 bad usage.";

namespace {

int Fail(const std::string& message) { return cli::Fail("verify", message); }

std::string Fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

}  // namespace

int VerifyCommand(int argc, char** argv, const HostConfig& config) {
  std::vector<double> frictions = config.verify.frictions;
  std::string out_dir = config.verify.out;
  VerifyOptions options;
  options.seed = config.explore.seed;
  options.arc_touches = static_cast<int>(config.verify.arc_touches);
  options.hemisphere_arcs = static_cast<int>(config.verify.hemisphere_arcs);
  options.slide_deg_per_s = config.verify.slide_deg_per_s;
  options.window_s = config.verify.window_s;
  options.drift = config.verify.drift;
  options.robot = config.settings.robot;
  bool check = false;
  std::string friction_text, tip_error_text;
  bool no_drift = false;
  CLI::App app{kVerifyHelp, "tactus verify"};
  app.add_option("--friction", friction_text, "friction ratios to run, 0 to 1 (default 0,0.3)");
  app.add_option("--seed", options.seed, "noise seed")->capture_default_str();
  app.add_option("--out", out_dir, "where verify.json and verify_points.csv go")
      ->capture_default_str();
  app.add_option("--arc-touches", options.arc_touches, "touches on the paper's arc")
      ->capture_default_str()
      ->check(CLI::Range(3, 200));
  app.add_option("--hemisphere-arcs", options.hemisphere_arcs,
                 "arcs over the apex, turned evenly, 17 touches each (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 24));
  app.add_option("--tip-error", tip_error_text,
                 "R[,X,Y,Z]: the real tip differs from the solvers' model by R mm in radius and "
                 "X,Y,Z mm in centre (sensor frame): what the verification is to catch");
  app.add_flag("--no-drift", no_drift, "a sensor without drift");
  app.add_flag("--check", check,
               "exit 1 unless, over the hemisphere at every friction, the full-wrench fit's "
               "radius is within 0.05 mm of the tip and its RMS residual within 1.5 times the "
               "noise floor");
  if (const int rc = cli::Parse(app, argc, argv, "verify"); rc >= 0) return rc;
  if (no_drift) options.drift = false;
  if (!friction_text.empty()) {
    if (!cli::ParseDoubles(friction_text, frictions)) frictions.clear();
    for (double mu : frictions) {
      if (!(mu >= 0.0 && mu <= 1.0)) frictions.clear();
    }
    if (frictions.empty()) return Fail("--friction wants ratios from 0 to 1, as 0,0.3");
  }
  if (!tip_error_text.empty()) {
    std::vector<double> values;
    if (!cli::ParseDoubles(tip_error_text, values)) values.clear();
    for (double d : values) {
      if (!(std::abs(d) <= 5.0)) values.clear();
    }
    if (values.size() != 1 && values.size() != 4)
      return Fail("--tip-error wants R or R,X,Y,Z in mm, each within 5");
    options.tip_radius_error = values[0] * 1e-3;
    if (values.size() == 4) options.tip_centre_error = Vec3(values[1], values[2], values[3]) * 1e-3;
  }

  std::ostringstream table, json, csv;
  table << "friction  set         solver  points  radius_mm  radius_err_mm  centre_err_mm  "
           "rms_mm  floor_mm  rms/floor  point_err_mm  friction_seen\n";
  json << "{\n  \"units\": \"mm\",\n  \"runs\": [";
  csv << "friction,touch,t_s,solver,x_mm,y_mm,z_mm,true_x_mm,true_y_mm,true_z_mm,"
         "radial_sigma_mm,friction_ratio\n";
  bool within = true;
  bool first = true;
  for (double mu : frictions) {
    options.friction = mu;
    VerifyResult r;
    std::cerr << "tactus verify: friction " << mu << " ..." << std::flush;
    const std::string problem = RunVerify(options, r);
    if (!problem.empty()) return Fail(problem);
    std::cerr << " " << r.robot_time_s << " s of robot time\n";
    for (const VerifyFit& f : r.fits) {
      const double ratio = f.noise_floor > 0.0 ? f.fit.rms / f.noise_floor : 0.0;
      table << Fixed(mu, 2) << "      " << f.set << std::string(12 - f.set.size(), ' ')
            << VerifySolverName(f.solver)
            << std::string(8 - std::string(VerifySolverName(f.solver)).size(), ' ') << f.points
            << "      " << Fixed(f.fit.radius * 1e3, 4) << "     " << Fixed(f.radius_error * 1e3, 4)
            << "        " << Fixed(f.centre_error * 1e3, 4) << "         "
            << Fixed(f.fit.rms * 1e3, 4) << "  " << Fixed(f.noise_floor * 1e3, 4) << "    "
            << Fixed(ratio, 2) << "       " << Fixed(f.point_error_rms * 1e3, 4) << "        "
            << Fixed(f.friction_ratio, 3) << "\n";
      json << (first ? "\n" : ",\n") << "    {\"friction\": " << mu << ", \"set\": \"" << f.set
           << "\", \"solver\": \"" << VerifySolverName(f.solver) << "\", \"points\": " << f.points
           << ", \"centre\": [" << f.fit.centre.x() * 1e3 << ", " << f.fit.centre.y() * 1e3 << ", "
           << f.fit.centre.z() * 1e3 << "], \"radius\": " << f.fit.radius * 1e3
           << ", \"algebraic_radius\": " << f.fit.algebraic_radius * 1e3
           << ", \"radius_error\": " << f.radius_error * 1e3
           << ", \"centre_error\": " << f.centre_error * 1e3 << ", \"rms\": " << f.fit.rms * 1e3
           << ", \"noise_floor\": " << f.noise_floor * 1e3 << ", \"rms_over_floor\": " << ratio
           << ", \"point_error_rms\": " << f.point_error_rms * 1e3
           << ", \"friction_seen\": " << f.friction_ratio << ", \"true_centre\": ["
           << r.tip_centre.x() * 1e3 << ", " << r.tip_centre.y() * 1e3 << ", "
           << r.tip_centre.z() * 1e3 << "], \"true_radius\": " << r.tip_radius * 1e3 << "}";
      first = false;
      if (f.set == "hemisphere" && f.solver == VerifySolver::kWrench &&
          !(std::abs(f.radius_error) <= 0.05e-3 && ratio <= 1.5 && f.points > 0)) {
        within = false;
      }
    }
    csv.precision(9);
    for (const VerifyPoint& p : r.points) {
      csv << mu << ',' << p.touch << ',' << p.t_s << ',' << VerifySolverName(p.solver) << ','
          << p.estimate.x() * 1e3 << ',' << p.estimate.y() * 1e3 << ',' << p.estimate.z() * 1e3
          << ',' << p.truth.x() * 1e3 << ',' << p.truth.y() * 1e3 << ',' << p.truth.z() * 1e3 << ','
          << p.radial_sigma * 1e3 << ',' << p.friction_ratio << '\n';
    }
  }
  json << "\n  ]\n}\n";
  const std::string written = WriteFilesAtomically(
      out_dir, {{"verify.json", json.str()}, {"verify_points.csv", csv.str()}});
  if (!written.empty()) return Fail(written);
  std::cout << table.str();
  std::cerr << "tactus verify: written to " << out_dir << "/\n";
  if (check && !within) {
    std::cerr << "tactus verify: OUTSIDE the bounds (hemisphere, full-wrench: radius within "
                 "0.05 mm, RMS within 1.5x the noise floor)\n";
    return 1;
  }
  return 0;
}

}  // namespace tactus::host
