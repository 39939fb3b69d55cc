#include "host/teleop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/controller.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/omni_sim.h"
#include "hal/sim/rig.h"
#include "hal/sim/scene_check.h"
#include "host/object_files.h"
#include "host/run_mcap.h"

namespace tactus::host {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The demonstration's tip path on the default bottle: standoff and pressed radii about its
// axis, the heights of the three touches.
constexpr double kStandoff = 0.0505, kPressed = 0.0417;
constexpr double kHeights[] = {0.040, 0.070, 0.100};

Vec3 TipAt(const TeleopOptions& o, double radius, double angle, double height) {
  return o.object_at + Vec3(radius * std::cos(angle), radius * std::sin(angle), height);
}

}  // namespace

Mat3 DeviceToWorld() {
  Mat3 r;
  r.col(0) = Vec3(0.0, -1.0, 0.0);
  r.col(1) = Vec3(0.0, 0.0, 1.0);
  r.col(2) = Vec3(-1.0, 0.0, 0.0);
  return r;
}

Vec3 TiltFromStylus(const Quat& anchor, const Quat& now, const Vec3& anchor_tilt) {
  const Mat3 to_world = DeviceToWorld();
  const Mat3 turn = to_world * (now * anchor.conjugate()).toRotationMatrix() * to_world.transpose();
  const Eigen::AngleAxisd tilt(turn * RotationFromVector(anchor_tilt));
  return tilt.angle() * tilt.axis();
}

std::vector<hal::StylusSample> DemoStylusScript(const TeleopOptions& o) {
  std::vector<hal::StylusSample> out;
  const Mat3 to_device = DeviceToWorld().transpose();
  Vec3 stylus = Vec3::Zero();
  Vec3 tip = TipAt(o, kStandoff, kPi, kHeights[0]);
  double t = 0.2;  // a moment of stillness first (the host re-zeroes)
  auto emit = [&](bool grey) {
    hal::StylusSample s;
    s.timestamp_ns = static_cast<std::uint64_t>(std::llround(t * 1e9));
    s.position = stylus;
    s.grey = grey;
    out.push_back(s);
    t += 0.001;
  };
  for (int i = 0; i < 300; ++i) emit(false);
  // The tip follows `path(s)`, s in [0, 1], over `seconds`, the clutch held.
  auto move = [&](auto&& path, double seconds) {
    const int n = static_cast<int>(seconds * 1000.0);
    for (int i = 1; i <= n; ++i) {
      const Vec3 next = path(static_cast<double>(i) / n);
      stylus += to_device * (next - tip) / o.scale;
      tip = next;
      emit(true);
    }
  };
  for (std::size_t k = 0; k < std::size(kHeights); ++k) {
    const double h = kHeights[k];
    const double a0 = kPi - (kPi / 6.0), a1 = kPi + (kPi / 6.0);
    const Vec3 from = tip, standoff = TipAt(o, kStandoff, a0, h);
    move([&](double s) { return Vec3(from + s * (standoff - from)); }, 1.5);
    move([&](double s) { return TipAt(o, kStandoff + s * (kPressed - kStandoff), a0, h); }, 1.0);
    // Round the bottle, with a 0.3 s gap in the stream half way on the second touch.
    const int n = 5000;  // 60 degrees in 5 s: 8.7 mm/s, within what the guard lets slide
    for (int i = 1; i <= n; ++i) {
      const Vec3 next = TipAt(o, kPressed, a0 + (a1 - a0) * i / n, h);
      stylus += to_device * (next - tip) / o.scale;
      tip = next;
      if (k == 1 && i == n / 2) t += 0.3;  // nothing arrives for 0.3 s
      emit(true);
    }
    move([&](double s) { return TipAt(o, kPressed + s * (kStandoff - kPressed), a1, h); }, 1.0);
    // The clutch released, the stylus back to the centre of its workspace; the tip holds.
    const Vec3 back = stylus;
    for (int i = 1; i <= 500; ++i) {
      stylus = back * (1.0 - i / 500.0);
      emit(false);
    }
  }
  for (int i = 0; i < 300; ++i) emit(false);
  return out;
}

std::string RunTeleop(const TeleopOptions& o, const std::vector<hal::StylusSample>& stylus,
                      TeleopResult& result) {
  result = TeleopResult{};
  if (stylus.empty()) return "no stylus samples";
  if (!(o.scale > 0.0 && o.scale <= 100.0 && o.force_scale >= 0.0 && o.force_scale <= 100.0 &&
        o.max_feedback_n >= 0.0 && o.max_feedback_n <= 3.3 && o.stale_s > 0.0 &&
        o.max_tip_speed > 0.0 && o.max_tip_speed <= 0.5 && o.max_contact_force_n > 0.0 &&
        o.force_limit_n > 0.0 && o.force_limit_n <= safety::kMaxForceLimitN))
    return "bad teleop options (scale 0-100, feedback 0-3.3 N, positive staleness, speed "
           "and force limits, the hard limit at most " +
           std::to_string(static_cast<int>(safety::kMaxForceLimitN)) + " N)";
  static ObjectStore objects;
  const sim::Shape* shape = nullptr;
  std::string problem = ResolveObject(o.object, objects, shape);
  if (!problem.empty()) return problem;
  sim::Scene scene;
  scene.SetObject(shape, Iso3(Eigen::Translation3d(o.object_at)));
  const sim::RigConfig rig_config = harness::RigConfigFor(o.settings.robot, o.seed);
  // The core's Controller runs the operator's mission: the force guard (its stop force the
  // option's), the supervisor's hard limit and watchdogs, the latched stop.
  ControllerConfig cc = harness::DefaultControllerConfig(rig_config, scene, o.settings);
  cc.teleop.stale_s = o.stale_s;
  cc.teleop.max_speed = o.max_tip_speed;
  cc.guard.stop_force_n = o.max_contact_force_n;
  cc.limits.force_limit_n = o.force_limit_n;
  static std::optional<Controller> holder;  // static: the core's state is large for a stack
  Controller& controller = holder.emplace();
  const Status configured = controller.Configure(cc);
  if (configured != Status::kOk)
    return std::string("the controller configuration is invalid (") + StatusName(configured) + ")";
  const Vec3 start = TipAt(o, kStandoff, kPi, kHeights[0]);
  kinematics::JointVector q;
  q << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  const auto q0 = controller.JointsForTip(start, q);
  if (!q0.ok()) return "the start of the tip's path is out of the arm's reach";
  sim::Rig rig(rig_config, scene, q0.value());
  {  // the scene as an exploration would need it, but no envelope: the operator goes anywhere
    sim::SceneLimits limits;
    limits.world_from_sensor = rig.WorldFromSensor();
    limits.tool = rig_config.tool;
    const std::string refused = sim::CheckScene(scene, limits);
    if (!refused.empty()) return "the rig refuses the scene: " + refused;
  }
  sim::OmniSim omni;
  if (omni.SetReplay(stylus.data(), stylus.size()) != Status::kOk) return "bad stylus samples";
  const Mat3 to_world = DeviceToWorld();
  const std::uint64_t end_ns = stylus.back().timestamp_ns + 500'000'000ull;
  bool clutch = false, finished = false, first = true;
  Vec3 target = start, anchor_stylus = Vec3::Zero(), anchor_tip = start;
  Vec3 tilt = Vec3::Zero(), anchor_tilt = Vec3::Zero();
  Quat anchor_turn = Quat::Identity();
  Status arm_status = Status::kOk;
  double last_record = -1.0, next_feedback_row = 0.0;
  ControllerOutputs out;
  const auto wall_start = std::chrono::steady_clock::now();
  safety::Trip last_trip = safety::Trip::kNone;
  while (rig.now_ns() < end_ns) {
    ControllerInputs in = harness::StepRig(rig, first, arm_status);
    if (first) in.command = Command::kStartTeleop;
    first = false;
    hal::StylusSample s;
    const Status read = finished ? Status::kNotEnoughData : omni.Read(in.now_ns, s);
    if (read == Status::kNotEnoughData) finished = true;
    if (read == Status::kOk) {
      if (s.grey && !clutch) {  // the clutch closes: the stylus and the tip line up here
        anchor_stylus = s.position;
        anchor_tip = target;
        anchor_turn = s.orientation;
        anchor_tilt = tilt;
      }
      clutch = s.grey;
      if (clutch) {
        target = anchor_tip + o.scale * (to_world * (s.position - anchor_stylus));
        if (o.follow_orientation) tilt = TiltFromStylus(anchor_turn, s.orientation, anchor_tilt);
      }
      // Released, the last target stays: the tip holds while the stylus is repositioned.
      in.teleop_new = true;
      in.teleop_target = target;
      in.teleop_tilt = tilt;
    }
    out = controller.Step(in);
    arm_status = out.arm_command_valid ? rig.CommandJoints(out.arm_command) : Status::kOk;
    if (out.teleop_stale) ++result.stale_steps;
    const double t = static_cast<double>(rig.now_ns()) * 1e-9;
    const Vec3 force_world = out.world_from_sensor.linear() * out.wrench.force;
    result.max_tilt_rad =
        std::max(result.max_tilt_rad,
                 Eigen::AngleAxisd(out.world_from_sensor.linear() * cc.tool_orientation.transpose())
                     .angle());
    const sim::ContactState& truth = rig.contact();
    result.max_contact_force = std::max(
        result.max_contact_force, (truth.tip.force + truth.shaft.force + truth.table.force).norm());
    // Feedback: what the tip feels, in the device's frame, scaled and clipped; none while the
    // core holds the tip for a stale stream, or once it has stopped.
    const bool feel = out.teleop && !out.teleop_stale && out.trip == safety::Trip::kNone;
    Vec3 feedback = Vec3::Zero();
    if (feel) {
      feedback = o.force_scale * (to_world.transpose() * force_world);
      const double n = feedback.norm();
      if (n > o.max_feedback_n) feedback *= o.max_feedback_n / n;
    }
    omni.SetForce(rig.now_ns(), feedback);
    const double rendered = omni.rendered().force.norm();
    result.max_feedback = std::max(result.max_feedback, rendered);
    if (out.teleop_stale) result.stale_max_rendered = std::max(result.stale_max_rendered, rendered);
    if (out.transitioned || out.trip != last_trip) {
      result.record.events.push_back({t, out.state, out.reason, out.trip, out.tip});
      last_trip = out.trip;
    }
    if (t >= next_feedback_row) {
      result.feedback.push_back({t, feedback, omni.rendered().force, out.teleop_stale, clutch});
      next_feedback_row += 0.01;
      if (o.mcap != nullptr) {
        result.record.log.push_back({t, out.world_from_sensor.translation(), out.wrench, true,
                                     Quat(out.world_from_sensor.rotation()), rig.arm().position()});
        o.mcap->Update(result.record);
      }
      if (o.realtime)
        std::this_thread::sleep_until(wall_start + std::chrono::nanoseconds(rig.now_ns()));
    }
    // Contacts, as in exploration: the fusion solver on the core's conditioned wrench.
    if (out.in_contact && force_world.norm() > o.contact_threshold_n &&
        t - last_record >= o.record_period_s) {
      const contact::ContactEstimate e = contact::SolveFusion(cc.solver, out.wrench);
      if (e.ok()) {
        TeleopContact c;
        c.t_s = t;
        c.point = out.world_from_sensor * e.point;
        c.normal = -(out.world_from_sensor.linear() * e.normal);
        c.normal_force = e.normal_force;
        c.surface_error = std::abs(scene.QueryObject(c.point).distance);
        result.contacts.push_back(c);
        RecordedContact recorded;
        recorded.t_s = t;
        recorded.contact.point = c.point;
        recorded.contact.normal = c.normal;
        recorded.contact.normal_force = c.normal_force;
        recorded.surface_error_m = c.surface_error;
        result.record.contacts.push_back(recorded);
        last_record = t;
      }
    }
  }
  result.held_steps = controller.guard_limited_cycles();
  result.trip = out.trip;
  result.robot_time_s = static_cast<double>(rig.now_ns()) * 1e-9;
  result.record.robot_time_s = result.robot_time_s;
  return "";
}

}  // namespace tactus::host
