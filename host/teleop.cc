#include "host/teleop.h"

#include <algorithm>
#include <cmath>

#include "firmware/core/contact/contact_detector.h"
#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/contact/wrench_conditioner.h"
#include "firmware/core/controller.h"
#include "hal/sim/omni_sim.h"
#include "hal/sim/rig.h"
#include "hal/sim/rig_loop.h"
#include "host/object_files.h"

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
    const int n = 2500;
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
        o.max_tip_speed > 0.0 && o.max_tip_speed <= 0.5 && o.max_contact_force_n > 0.0))
    return "bad teleop options (scale 0-100, feedback 0-3.3 N, positive staleness, speed "
           "and force limits)";
  static ObjectStore objects;
  const sim::Shape* shape = nullptr;
  std::string problem = ResolveObject(o.object, objects, shape);
  if (!problem.empty()) return problem;
  sim::Scene scene;
  scene.SetObject(shape, Iso3(Eigen::Translation3d(o.object_at)));
  const sim::RigConfig rig_config = sim::DefaultRigConfig(o.seed);
  const ControllerConfig cc = sim::DefaultControllerConfig(rig_config, scene);
  Controller ik;
  if (ik.Configure(cc) != Status::kOk) return "the controller configuration is invalid";
  Vec3 target = TipAt(o, kStandoff, kPi, kHeights[0]);
  kinematics::JointVector q;
  q << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  const auto q0 = ik.JointsForTip(target, q);
  if (!q0.ok()) return "the start of the tip's path is out of the arm's reach";
  q = q0.value();
  sim::Rig rig(rig_config, scene, q);
  sim::OmniSim omni;
  if (omni.SetReplay(stylus.data(), stylus.size()) != Status::kOk) return "bad stylus samples";
  contact::WrenchConditioner conditioner(cc.conditioner);
  conditioner.StartRezero(100);
  const Mat3 to_world = DeviceToWorld();
  const double dt = rig.period_s();
  const std::uint64_t end_ns = stylus.back().timestamp_ns + 500'000'000ull;
  std::uint64_t last_sample_ns = 0;
  bool have_sample = false, clutch = false, finished = false;
  Vec3 desired = target, anchor_stylus = Vec3::Zero(), anchor_tip = target;
  Vec3 force_world = Vec3::Zero();
  double last_record = -1.0, next_feedback_row = 0.0;
  while (rig.now_ns() < end_ns) {
    const std::uint64_t now = rig.now_ns();
    hal::StylusSample s;
    const Status read = finished ? Status::kNotEnoughData : omni.Read(now, s);
    if (read == Status::kNotEnoughData) finished = true;
    if (read == Status::kOk) {
      have_sample = true;
      last_sample_ns = now;
      if (s.grey && !clutch) {  // the clutch closes: the stylus and the tip line up here
        anchor_stylus = s.position;
        anchor_tip = target;
      }
      clutch = s.grey;
      if (clutch) desired = anchor_tip + o.scale * (to_world * (s.position - anchor_stylus));
    }
    const bool stale = !have_sample || static_cast<double>(now - last_sample_ns) * 1e-9 > o.stale_s;
    if (stale) {
      desired = target;  // hold
      ++result.stale_steps;
    }
    // Towards `desired` at the speed limit. Going further in (against the measured force)
    // slows from half the force limit and stops at it: the arm lags its target by a few
    // cycles, so a limit that only acted once exceeded would overshoot.
    Vec3 step = desired - target;
    const double max_step = o.max_tip_speed * dt;
    if (step.norm() > max_step) step *= max_step / step.norm();
    const double force = force_world.norm();
    if (force > 0.5 * o.max_contact_force_n) {
      const Vec3 out = force_world / force;  // the object pushes the tip outwards
      const double in = -step.dot(out);
      const double allowed =
          std::max(0.0, max_step * (o.max_contact_force_n - force) / (0.5 * o.max_contact_force_n));
      if (in > allowed) {
        step += (in - allowed) * out;
        ++result.held_steps;
      }
    }
    target += step;
    if (rig.ArmCycleDue()) {
      const auto joints = ik.JointsForTip(target, q);
      if (joints.ok() && rig.CommandJoints(joints.value()) == Status::kOk) q = joints.value();
    }
    rig.Step();
    const double t = static_cast<double>(rig.now_ns()) * 1e-9;
    const Iso3 world_from_sensor = rig.WorldFromSensor();
    const contact::ConditionedWrench w =
        conditioner.Update(rig.sample().raw, rig.GravityInSensor());
    force_world =
        w.status == Status::kOk ? Vec3(world_from_sensor.linear() * w.wrench.force) : Vec3::Zero();
    result.max_contact_force = std::max(result.max_contact_force, rig.contact().tip.force.norm());
    // Feedback: what the tip feels, in the device's frame, scaled and clipped; none when stale.
    Vec3 feedback = Vec3::Zero();
    if (!stale) {
      feedback = o.force_scale * (to_world.transpose() * force_world);
      const double n = feedback.norm();
      if (n > o.max_feedback_n) feedback *= o.max_feedback_n / n;
    }
    omni.SetForce(rig.now_ns(), feedback);
    const double rendered = omni.rendered().force.norm();
    result.max_feedback = std::max(result.max_feedback, rendered);
    if (stale) result.stale_max_rendered = std::max(result.stale_max_rendered, rendered);
    if (t >= next_feedback_row) {
      result.feedback.push_back({t, feedback, omni.rendered().force, stale, clutch});
      next_feedback_row += 0.01;
    }
    // Contacts, as in exploration.
    if (w.status == Status::kOk && force_world.norm() > o.contact_threshold_n &&
        t - last_record >= o.record_period_s) {
      const contact::ContactEstimate e = contact::SolveFusion(cc.solver, w.wrench);
      if (e.ok()) {
        TeleopContact c;
        c.t_s = t;
        c.point = world_from_sensor * e.point;
        c.normal = -(world_from_sensor.linear() * e.normal);
        c.normal_force = e.normal_force;
        c.surface_error = std::abs(scene.QueryObject(c.point).distance);
        result.contacts.push_back(c);
        last_record = t;
      }
    }
  }
  result.robot_time_s = static_cast<double>(rig.now_ns()) * 1e-9;
  return "";
}

}  // namespace tactus::host
