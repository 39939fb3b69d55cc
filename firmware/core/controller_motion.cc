// The controller's motion (firmware/core/controller.h): the joints for the commanded pose
// (the tip and the tool's tilt), a mission's motion through the force guard into the
// generator's next step, and the supervisor's check of the whole tool along it.
#include <cmath>

#include "firmware/core/controller.h"
#include "firmware/core/kinematics/inverse.h"

namespace tactus {
namespace {
// A tilt measured at the start below this is the home orientation's rounding (rad).
constexpr double kHomeTiltRad = 1e-9;
// The guard's turn rate cap, quantised down to this (rad/s) so that a cap moving with the
// force's noise does not re-plan the turn every cycle.
constexpr double kTurnCapQuantum = 0.005;
// A cap at or above this multiple of the per-axis angular limit cannot bind (the tilt's
// rate is at most sqrt(3) times it): none is set.
constexpr double kTurnCapNone = 1.7320508075688772;
}  // namespace

Result<JointVector> Controller::JointsForTip(const Vec3& tip, const JointVector& near) const {
  return JointsForPose(tip, Vec3::Zero(), near);
}

// At rest where the arm was last measured: the tip there, the tool's tilt the measured
// orientation's off the home one (none, to rounding, from home), the command the joints.
void Controller::SettleOnMeasured() {
  motion_ = {};
  motion_.tip.position = tip_;
  const Eigen::AngleAxisd off(world_from_sensor_.linear() * config_.tool_orientation.transpose());
  if (off.angle() > kHomeTiltRad) motion_.tilt.position = off.angle() * off.axis();
  commanded_ = measured_;
}

Mat3 Controller::ToolOrientation(const Vec3& tilt) const {
  if (tilt.norm() == 0.0) return config_.tool_orientation;
  return RotationFromVector(tilt) * config_.tool_orientation;
}

Vec3 Controller::BoundedTilt(const Vec3& tilt) const {
  const double angle = tilt.norm();
  if (!(angle > config_.max_tilt_rad)) return tilt;
  return tilt * (config_.max_tilt_rad / angle);
}

Result<JointVector> Controller::JointsForPose(const Vec3& tip, const Vec3& tilt,
                                              const JointVector& near) const {
  const Mat3 orientation = ToolOrientation(tilt);
  Iso3 world_from_sensor = Iso3::Identity();
  world_from_sensor.linear() = orientation;
  world_from_sensor.translation() = tip - orientation * config_.solver.tool.tip_centre;
  const Iso3 flange = world_from_sensor * config_.solver.tool.flange_from_sensor.inverse();
  Result<JointVector> q = kinematics::SolveNearest(config_.arm, flange, near);
  if (q.status() == Status::kSingular) return q.value();
  return q;
}

bool Controller::MissionStep(const explore::ExplorerOutputs& eo, bool trapped, bool unlisted,
                             const Vec3& force, double dt, ControllerOutputs& out,
                             motion::PoseStep& step) {
  if (unlisted) {
    supervisor_.Latch(safety::Trip::kNoTransition);
  } else if (trapped) {
    supervisor_.Latch(safety::Trip::kTrapped);
  }
  out.transitioned = eo.transitioned;
  out.reason = eo.reason;
  if (eo.record) {
    out.contact_recorded = true;
    out.contact = eo.contact;
  }
  if (eo.request_rezero) {
    static_cast<void>(conditioner_.StartRezero(config_.rezero_samples));
    detector_.Reset();
    in_contact_ = false;
  }
  GuardedStep(eo, force, dt, step);
  if (supervisor_.CheckMotion(ToolMotion(step.next)) == safety::Trip::kNone) return true;
  generator_.Brake(motion_, dt, step);
  return false;
}

safety::MotionCheck Controller::ToolMotion(const motion::PoseState& next) const {
  safety::MotionCheck check{next.tip.position, next.tip.velocity, next.tip.acceleration};
  // The shaft's far end, at the sensor, in the orientation the tool is turned to.
  check.has_tool_end = true;
  check.tool_end =
      next.tip.position - ToolOrientation(next.tilt.position) * config_.solver.tool.tip_centre;
  return check;
}

void Controller::GuardedStep(const explore::ExplorerOutputs& eo, const Vec3& force, double dt,
                             motion::PoseStep& step) {
  const double k = host_mission_ ? guard_.PlanningStiffness(host_.stiffness_measured(),
                                                            host_.TipAndShaftMayMeet())
                                 : guard_.PlanningStiffness(explorer_.stiffness_measured(),
                                                            explorer_.TipAndShaftMayMeet());
  const Vec3& tip = motion_.tip.position;
  const Vec3 tilt = BoundedTilt(eo.tilt);
  bool limited = false;
  // The turn's rate, quantised down as the line's speed cap is below (5 mrad/s); none where
  // it does not bind (an upright tool holding its tilt is not re-planned for it). A tilt at
  // rest on its target does not turn this step and reads no cap: it is left as it is (on the
  // M7, the turn's guard and the tool's orientation cost about 360 instructions a step).
  if (!motion::PoseGenerator::TiltAtRest(motion_, tilt)) {
    const Vec3 sensor =
        tip - ToolOrientation(motion_.tilt.position) * config_.solver.tool.tip_centre;
    double turn = guard_.TurnRateCap(force, k, guard_.ToolClearance(tip, sensor));
    turn = std::floor(turn / kTurnCapQuantum) * kTurnCapQuantum;
    generator_.SetTurnCap(turn < kTurnCapNone * config_.angular.velocity ? std::fmax(turn, 1e-6)
                                                                         : 0.0);
  }
  switch (eo.mode) {
    case explore::MotionMode::kHold:
      generator_.ToVelocity(motion_, Vec3::Zero(), tilt, dt, step);
      break;
    case explore::MotionMode::kPosition: {
      const Vec3 target = guard_.ClampTarget(eo.target);
      double cap = guard_.LineSpeedCap(target - tip, force, tip, k);
      // Quantised down (0.5 mm/s), so that a cap moving with the force's noise does not make
      // the generator plan afresh every cycle.
      cap = std::floor(cap / 0.0005) * 0.0005;
      const double wanted = eo.speed_cap > 0.0 ? eo.speed_cap : config_.limits.speed_limit;
      limited = cap < wanted || target != eo.target;
      generator_.SetSpeedCap(std::fmax(std::fmin(wanted, cap), 1e-6));
      generator_.ToPose(motion_, target, tilt, dt, step);
      break;
    }
    case explore::MotionMode::kVelocity: {
      const Vec3 v = guard_.LimitVelocity(eo.target, force, tip, k);
      limited = (v - eo.target).norm() > 1e-12;
      generator_.ToVelocity(motion_, v, tilt, dt, step);
      break;
    }
  }
  if (limited) ++guard_limited_;
}

}  // namespace tactus
