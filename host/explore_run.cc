#include "host/explore_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace tactus::host {

double ExploreResult::SurfaceErrorRms() const {
  if (contacts.empty()) return 0.0;
  double sum = 0.0;
  for (const RecordedContact& c : contacts) sum += c.surface_error_m * c.surface_error_m;
  return std::sqrt(sum / static_cast<double>(contacts.size()));
}

double ExploreResult::SurfaceErrorMax() const {
  double m = 0.0;
  for (const RecordedContact& c : contacts) m = std::fmax(m, c.surface_error_m);
  return m;
}

sim::RigConfig DefaultRigConfig(std::uint64_t seed) {
  sim::RigConfig rig;
  rig.sensor.seed = seed;
  rig.arm.seed = seed * 0x9E3779B97F4A7C15ull + 1;
  return rig;
}

ControllerConfig DefaultControllerConfig(const sim::RigConfig& rig, const sim::Scene& scene) {
  ControllerConfig c;
  c.arm = rig.arm.model;
  c.solver.tool = rig.tool;
  c.arm_cycle_s = rig.arm.cycle_s;
  c.sensor_period_s = 1.0 / rig.sensor.rate_hz;
  c.gravity_world = rig.gravity_world;
  // The tool's weight as a calibration finds it (`tactus calibrate`, issue 7): here the
  // rig's nominal probe. Re-zeroing before each plane removes what is left with the bias.
  c.conditioner.gravity.mass = rig.tool_mass_kg;
  c.conditioner.gravity.mass_moment = rig.tool_mass_kg * rig.tool_centre_of_mass;
  c.rezero_samples = static_cast<std::uint32_t>(std::lround(0.1 * rig.sensor.rate_hz));
  // Where the object is expected: the placement's position (the paper places the tip near
  // the object by hand).
  const Vec3 at = scene.world_from_object().translation();
  c.explorer.centre_guess = at.head<2>();
  c.explorer.planes.first_z = at.z() + 0.012;
  c.limits.workspace_lower = Vec3(at.x() - 0.25, at.y() - 0.25, at.z() + 0.008);
  c.limits.workspace_upper = Vec3(at.x() + 0.25, at.y() + 0.25, at.z() + 0.60);
  return c;
}

ControllerOutputs StepRigAndController(sim::Rig& rig, Controller& controller, bool start,
                                       Status& arm_status) {
  const Status sample = rig.Step();
  ControllerInputs in;
  in.now_ns = rig.now_ns();
  in.ft_new = sample == Status::kOk;
  in.ft_raw = rig.sample().raw;
  in.ft_device_status = rig.sample().device_status;
  in.joints_new = rig.ArmCycleDue() || start;
  if (in.joints_new) in.joints = rig.JointFeedback();
  in.arm_cycle = rig.ArmCycleDue();
  in.arm_status = arm_status;
  in.command = start ? Command::kStart : Command::kNone;
  ControllerOutputs out = controller.Step(in);
  arm_status = out.arm_command_valid ? rig.CommandJoints(out.arm_command) : Status::kOk;
  return out;
}

std::string RunExplore(const sim::RigConfig& rig_config, const ControllerConfig& controller_config,
                       const sim::Scene& scene, const ExploreOptions& options,
                       const ProgressFn& progress, ExploreResult& result) {
  if (rig_config.Validate() != Status::kOk) return "the rig configuration is invalid";
  Controller controller;
  const Status configured = controller.Configure(controller_config);
  if (configured != Status::kOk) {
    return std::string("the controller configuration is invalid (") + StatusName(configured) + ")";
  }
  const explore::ExplorerConfig& ec = controller.config().explorer;
  const Eigen::Vector2d start_xy =
      ec.centre_guess +
      ec.search_radius * Eigen::Vector2d(std::cos(ec.start_azimuth), std::sin(ec.start_azimuth));
  const Vec3 home(start_xy.x(), start_xy.y(), ec.safe_z);
  JointVector seed_q;
  seed_q << std::atan2(home.y(), home.x()), 0.3, 1.8, 0.0, 1.0, 0.0;
  const Result<JointVector> q0 = controller.JointsForTip(home, seed_q);
  if (!q0.ok()) {
    return std::string("the start position is out of the arm's reach (") + StatusName(q0.status()) +
           ")";
  }
  sim::Rig rig(rig_config, scene, q0.value());

  const auto wall_start = std::chrono::steady_clock::now();
  auto last_progress = wall_start;
  const std::uint64_t log_every = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(options.log_period_s / rig.period_s())));
  const std::uint64_t max_steps =
      static_cast<std::uint64_t>(options.max_robot_time_s / rig.period_s());
  Status arm_status = Status::kOk;
  safety::Trip last_trip = safety::Trip::kNone;
  for (std::uint64_t step = 0; step < max_steps; ++step) {
    const ControllerOutputs out = StepRigAndController(rig, controller, step == 0, arm_status);
    const double t = static_cast<double>(rig.now_ns()) * 1e-9;
    if (arm_status != Status::kOk) ++result.arm_refusals;

    const sim::ContactState& truth = rig.contact();
    const Vec3 total = truth.tip.force + truth.shaft.force + truth.table.force;
    result.max_force_n = std::fmax(result.max_force_n, total.norm());
    if (out.transitioned || out.trip != last_trip) {
      result.events.push_back({t, out.state, out.reason, out.trip, out.tip});
      last_trip = out.trip;
    }
    if (out.contact_recorded) {
      RecordedContact c;
      c.t_s = t;
      c.contact = out.contact;
      c.tip_centre = out.tip;
      c.tip_point = out.world_from_sensor * out.estimate.point;
      c.wrench = out.wrench;
      c.status = out.estimate.status;
      c.point_sigma_m = out.estimate.point_sigma;
      c.surface_error_m = std::abs(scene.QueryObject(out.contact.point).distance);
      c.shaft_touching = truth.shaft.active;
      if (c.shaft_touching) ++result.shaft_contacts_recorded;
      result.contacts.push_back(c);
    }
    if (step % log_every == 0) {
      result.log.push_back({t, out.world_from_sensor.translation(), out.wrench});
    }
    if (progress && (step & 1023) == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::seconds(1)) {
        last_progress = now;
        char line[200];
        std::snprintf(line, sizeof line, "robot %6.1f s  planes %3u  contacts %5zu  z %6.1f mm  %s",
                      t, controller.explorer().planes_closed(), result.contacts.size(),
                      out.tip.z() * 1e3, explore::StateName(out.state));
        progress(line);
      }
    }
    if (out.done || out.trip != safety::Trip::kNone) break;
  }
  const auto wall_end = std::chrono::steady_clock::now();
  result.wall_time_s = std::chrono::duration<double>(wall_end - wall_start).count();
  result.robot_time_s = static_cast<double>(rig.now_ns()) * 1e-9;
  const explore::Explorer& e = controller.explorer();
  result.planes = e.planes_closed();
  for (std::size_t i = 0; i < e.planner().count(); ++i)
    result.plane_summaries.push_back(e.planner().plane(i));
  result.planes_given_up = e.planes_given_up();
  result.top_contacts = e.top_contacts();
  result.stiffness_n_per_m = e.stiffness();
  result.supervisor_trips = controller.supervisor().trip_count();
  result.trip = controller.supervisor().trip();
  result.finished = e.done();
  result.complete = result.finished && result.planes_given_up == 0 && result.top_contacts > 0 &&
                    result.supervisor_trips == 0 && result.planes > 0;
  return "";
}

}  // namespace tactus::host
