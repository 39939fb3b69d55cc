// The paper's verification (section IV) on the simulated rig: the fingertip held still, a
// second sphere pressed on it along an arc, the recovered contact points (world frame,
// through the arm's kinematics and the sensor's pose) fitted with a sphere and compared
// with the real tip. For the paper's rule, the full-wrench solver and the fusion solver side
// by side, on the paper's single arc and over a hemisphere of arcs.
//
// Every solver places its point on the tip sphere of its tool model, so the fit returns
// that model's sphere through the whole chain: it checks the kinematics, the transforms
// and the tool model against the real tip (a tip off its drawing shows as a radius and
// centre error). Where on the sphere each solver puts the point is the point error against
// the true contact: the paper's rule's friction bias shows there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/math.h"
#include "firmware/config/robot.h"
#include "host/model/fit.h"

namespace tactus::host {

struct VerifyOptions {
  double friction = 0.3;         // kinetic friction of probe on tip (static: +0.05)
  double slide_deg_per_s = 2.0;  // the probe rolls on while it dwells, so friction acts
  int arc_touches = 9;           // the paper's arc: -30 to 90 degrees
  int hemisphere_arcs = 3;       // arcs through the apex, -30 to 210 degrees, turned
  int hemisphere_touches = 17;   // evenly about the tool axis; touches per arc
  double window_s = 0.25;        // each point: the mean wrench over this long
  double settle_s = 0.5;         // skipped at the start of each dwell
  std::uint64_t seed = 1;
  bool drift = true;  // the sensor drifts (re-zeroed before and after each touch)
  // The real tip against the solvers' tool model: a tip made or mounted off its drawing.
  // The fit is of the points as the solvers place them, so it shows the model's sphere;
  // the point error and the centre error against the real tip show the difference.
  double tip_radius_error = 0.0;         // m, real - modelled radius
  Vec3 tip_centre_error = Vec3::Zero();  // m, sensor frame, real - modelled centre
  // The robot verified: its arm, its tool (the solvers' model of the tip) and its sensor (the
  // simulated one's noise, drift and range, and the solvers' weights): the configuration's.
  config::Robot robot;
};

enum class VerifySolver { kPaper, kWrench, kFusion };
const char* VerifySolverName(VerifySolver s);

struct VerifyPoint {
  int touch = 0;
  double t_s = 0.0;
  VerifySolver solver = VerifySolver::kPaper;
  Vec3 estimate = Vec3::Zero();  // world, m
  Vec3 truth = Vec3::Zero();     // the true contact point at the window's middle
  double radial_sigma = 0.0;     // m: the sensor noise's share along the tip normal
  double friction_ratio = 0.0;   // tangential / normal force, as the solver saw it
};

struct VerifyFit {
  std::string set;  // "arc" or "hemisphere"
  VerifySolver solver = VerifySolver::kPaper;
  model::SphereFit fit;
  std::size_t points = 0;
  double centre_error = 0.0;     // m, |fitted centre - true tip centre|
  double radius_error = 0.0;     // m, fitted - true tip radius
  double point_error_rms = 0.0;  // m, estimate vs true point
  double noise_floor = 0.0;      // m, RMS radial sigma of the windows (sensor noise alone)
  double friction_ratio = 0.0;   // mean over the points
};

struct VerifyResult {
  Vec3 tip_centre = Vec3::Zero();  // the truth
  double tip_radius = 0.0;
  std::vector<VerifyPoint> points;
  std::vector<VerifyFit> fits;
  double robot_time_s = 0.0;
};

// "" or why it could not run (bad options, the pose unreachable).
std::string RunVerify(const VerifyOptions& options, VerifyResult& result);

}  // namespace tactus::host
