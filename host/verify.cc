#include "host/verify.h"

#include <cmath>

#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/contact/paper_rule.h"
#include "firmware/core/contact/wrench_solver.h"
#include "firmware/core/kinematics/inverse.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/rig.h"
#include "hal/sim/verification_probe.h"

namespace tactus::host {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr VerifySolver kSolvers[] = {VerifySolver::kPaper, VerifySolver::kWrench,
                                     VerifySolver::kFusion};

contact::ContactEstimate Solve(VerifySolver s, const contact::SolverConfig& c, const Wrench& w) {
  switch (s) {
    case VerifySolver::kPaper:
      return contact::SolvePaperRule(c, w);
    case VerifySolver::kWrench:
      return contact::SolveFullWrench(c, w);
    case VerifySolver::kFusion:
      return contact::SolveFusion(c, w);
  }
  return {};
}

// One arc of touches: the rig held still, the probe pressing; appends the window points.
std::string RunArc(const VerifyOptions& o, const sim::VerificationProbeConfig& pc,
                   const Vec3& across, int first_touch, VerifyResult& result) {
  sim::RigConfig config =
      harness::RigConfigFor(o.robot, o.seed + static_cast<std::uint64_t>(first_touch));
  if (!o.drift) config.sensor.drift_10min.setZero();
  config.material.kinetic_friction = o.friction;
  config.material.static_friction = o.friction > 0.0 ? o.friction + 0.05 : 0.0;
  // The tool pointing down, the tip centre at (450, 0, 150) mm.
  const Vec3 tip(0.45, 0.0, 0.15);  // the modelled tip's centre
  Iso3 sensor = Iso3::Identity();
  sensor.linear() = Vec3(1, -1, -1).asDiagonal();
  sensor.translation() = tip - sensor.linear() * config.tool.tip_centre;
  kinematics::JointVector seed;
  seed << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  const auto q = kinematics::SolveNearest(config.arm.model, sensor, seed);
  if (!q.ok()) return "the verification pose is out of the arm's reach";
  config.tool.tip_radius += o.tip_radius_error;
  config.tool.tip_centre += o.tip_centre_error;
  const Vec3 axis = sensor.linear() * config.tool.Axis();
  const Vec3 real_tip = tip + sensor.linear() * o.tip_centre_error;
  sim::VerificationProbe probe(pc, real_tip, axis, across, config.tool.tip_radius);
  sim::Scene scene;
  scene.has_table = false;
  scene.SetObject(&probe.shape(), probe.PoseAt(0.0));
  sim::Rig rig(config, scene, q.value());
  const Iso3 world_from_sensor = rig.WorldFromSensor();
  result.tip_centre = world_from_sensor * config.tool.tip_centre;  // the real tip
  result.tip_radius = config.tool.tip_radius;
  contact::SolverConfig solver;  // told of the robot's tool, not the real tip's errors
  config::DescribeToolAndSensor(o.robot, solver);

  const double dt = rig.period_s();
  const double period = pc.approach_s + pc.dwell_s + pc.retreat_s;
  const auto per_window = static_cast<long>(std::lround(o.window_s / dt));
  const auto steps = static_cast<long>(std::lround(probe.duration_s() / dt));
  // Each touch: the zero before it (the first 0.2 s of its period, the probe clear: the
  // tool's weight, the bias and the drift so far) and after it (the last 0.2 s, the probe
  // clear again); each window's zero is interpolated between the two in time, which takes
  // out the drift's straight-line part over the touch.
  struct Window {
    Vec6 sum = Vec6::Zero();
    long count = 0;
    double t_mid = 0.0;
  };
  std::vector<Window> windows;
  Window open;
  Vec6 before = Vec6::Zero(), after = Vec6::Zero();
  long n_before = 0, n_after = 0;
  for (long i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) * dt;
    rig.SetObjectPose(probe.PoseAt(t));
    rig.Step();
    const Vec6 raw = rig.sample().raw.AsVector();
    const int touch = probe.DwellingAt(t);
    const double start = std::floor(t / period) * period;
    const double local = t - start;
    if (local < 0.2) {
      before += raw;
      ++n_before;
    } else if (local >= period - 0.2) {
      after += raw;
      ++n_after;
    } else if (touch >= 0 && local >= pc.approach_s + o.settle_s) {
      open.sum += raw;
      if (++open.count == per_window) {
        open.t_mid = t - 0.5 * (static_cast<double>(open.count) - 1.0) * dt;
        windows.push_back(open);
        open = Window{};
      }
    } else {
      open = Window{};
    }
    if (i + 1 < steps && std::floor((t + dt) / period) * period == start) continue;
    // The touch's period ends: solve its windows.
    const int k = static_cast<int>(std::lround(start / period));
    const Vec6 z0 = before / static_cast<double>(std::max(1L, n_before));
    const Vec6 z1 = after / static_cast<double>(std::max(1L, n_after));
    const double t0 = start + 0.1, t1 = start + period - 0.1;
    for (const Window& w : windows) {
      const Vec6 zero = z0 + (z1 - z0) * ((w.t_mid - t0) / (t1 - t0));
      const Wrench mean = Wrench::FromVector(w.sum / static_cast<double>(w.count) - zero);
      const Vec3 truth = result.tip_centre + config.tool.tip_radius * probe.DirectionAt(w.t_mid);
      const contact::ContactEstimate floor = contact::SolveFusion(solver, mean);
      double radial_sigma = 0.0;
      if (floor.ok()) {
        radial_sigma =
            std::sqrt(std::max(0.0, floor.normal.dot(floor.point_covariance * floor.normal)) /
                      static_cast<double>(w.count));
      }
      for (VerifySolver s : kSolvers) {
        const contact::ContactEstimate e = Solve(s, solver, mean);
        if (!e.ok()) continue;
        result.points.push_back({first_touch + k, w.t_mid, s, world_from_sensor * e.point, truth,
                                 radial_sigma, e.friction_ratio});
      }
    }
    windows.clear();
    open = Window{};
    before.setZero();
    after.setZero();
    n_before = n_after = 0;
  }
  result.robot_time_s += probe.duration_s();
  return "";
}

VerifyFit Fit(const VerifyResult& r, const std::string& set, VerifySolver s, int from, int to) {
  VerifyFit f;
  f.set = set;
  f.solver = s;
  std::vector<Vec3> pts;
  double err2 = 0.0, floor2 = 0.0, mu = 0.0;
  for (const VerifyPoint& p : r.points) {
    if (p.solver != s || p.touch < from || p.touch >= to) continue;
    pts.push_back(p.estimate);
    err2 += (p.estimate - p.truth).squaredNorm();
    floor2 += p.radial_sigma * p.radial_sigma;
    mu += p.friction_ratio;
  }
  f.points = pts.size();
  if (pts.empty()) return f;
  const double n = static_cast<double>(pts.size());
  f.fit = model::FitSphere(pts);
  f.centre_error = (f.fit.centre - r.tip_centre).norm();
  f.radius_error = f.fit.radius - r.tip_radius;
  f.point_error_rms = std::sqrt(err2 / n);
  f.noise_floor = std::sqrt(floor2 / n);
  f.friction_ratio = mu / n;
  return f;
}

}  // namespace

const char* VerifySolverName(VerifySolver s) {
  switch (s) {
    case VerifySolver::kPaper:
      return "paper";
    case VerifySolver::kWrench:
      return "wrench";
    case VerifySolver::kFusion:
      return "fusion";
  }
  return "?";
}

std::string RunVerify(const VerifyOptions& o, VerifyResult& result) {
  result = VerifyResult{};
  if (!(o.friction >= 0.0 && o.friction <= 1.0)) return "the friction must be 0 to 1";
  if (o.arc_touches < 3 || o.arc_touches > 200 || o.hemisphere_touches < 3 ||
      o.hemisphere_touches > 200 || o.hemisphere_arcs < 0 || o.hemisphere_arcs > 24)
    return "touches must be 3 to 200 per arc, and 0 to 24 hemisphere arcs";
  if (!(o.window_s >= 0.01 && o.settle_s >= 0.0 && o.settle_s + o.window_s <= 3.0))
    return "the window (0.01 s or more) and the settling must fit in the 3 s dwell";
  sim::VerificationProbeConfig pc;
  pc.slide_deg_per_s = o.friction > 0.0 ? o.slide_deg_per_s : 0.0;
  // The paper's arc: -30 (clear of the shaft) to 90 degrees (the apex).
  pc.touches = o.arc_touches;
  if (pc.Validate() != Status::kOk) return "bad verification probe settings";
  std::string problem = RunArc(o, pc, Vec3::UnitX(), 0, result);
  if (!problem.empty()) return problem;
  // The hemisphere: arcs over the apex from side to side, turned evenly about the axis.
  pc.touches = o.hemisphere_touches;
  pc.arc_from_deg = -30.0;
  pc.arc_to_deg = 210.0;
  for (int k = 0; k < o.hemisphere_arcs; ++k) {
    const double yaw = kPi * k / o.hemisphere_arcs;
    const Vec3 across(std::cos(yaw), std::sin(yaw), 0.0);
    problem = RunArc(o, pc, across, o.arc_touches + k * o.hemisphere_touches, result);
    if (!problem.empty()) return problem;
  }
  const int hemisphere_end = o.arc_touches + o.hemisphere_arcs * o.hemisphere_touches;
  for (VerifySolver s : kSolvers) result.fits.push_back(Fit(result, "arc", s, 0, o.arc_touches));
  if (o.hemisphere_arcs > 0) {
    for (VerifySolver s : kSolvers)
      result.fits.push_back(Fit(result, "hemisphere", s, o.arc_touches, hemisphere_end));
  }
  return "";
}

}  // namespace tactus::host
