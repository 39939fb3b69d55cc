#include "hal/sim/arm_sim.h"

#include <cmath>

#include "firmware/core/kinematics/forward.h"
#include "firmware/core/kinematics/inverse.h"

namespace tactus::sim {

Status ArmSimConfig::Validate() const {
  if (model.Validate() != Status::kOk) return Status::kInvalidArgument;
  if (!std::isfinite(cycle_s) || !std::isfinite(servo_time_constant_s) ||
      !max_velocity.allFinite() || !max_acceleration.allFinite() ||
      !std::isfinite(encoder_noise_rad)) {
    return Status::kNotFinite;
  }
  if (cycle_s <= 0.0 || cycle_s > 0.1 || delay_cycles < 0 || delay_cycles > kMaxDelayCycles ||
      servo_time_constant_s <= 0.0 || max_velocity.minCoeff() <= 0.0 ||
      max_acceleration.minCoeff() <= 0.0 || encoder_noise_rad < 0.0) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

ArmSim::ArmSim(const ArmSimConfig& config, const JointVector& initial)
    : config_(config),
      random_(config.seed),
      q_(initial),
      qd_(JointVector::Zero()),
      accepted_(initial),
      setpoint_(initial) {
  pipeline_.fill(initial);
}

Status ArmSim::Command(const JointVector& target) {
  Status status = Status::kOk;
  if (!target.allFinite()) {
    status = Status::kNotFinite;
  } else if (!config_.model.WithinLimits(target)) {
    status = Status::kJointLimit;
  } else if (((target - accepted_).cwiseAbs().array() >
              1.5 * config_.max_velocity.array() * config_.cycle_s)
                 .any()) {
    status = Status::kInvalidArgument;  // MELFA: "excessive speed" on a target jump
  }
  if (status == Status::kOk) {
    accepted_ = target;
  } else {
    ++refused_;
  }
  // The pipeline moves on every cycle, carrying the held target when one is refused.
  const int slots = config_.delay_cycles + 1;
  pipeline_[static_cast<std::size_t>(head_)] = accepted_;
  head_ = (head_ + 1) % slots;
  setpoint_ = pipeline_[static_cast<std::size_t>(head_)];
  return status;
}

Status ArmSim::CommandPose(const Iso3& flange) {
  const Result<JointVector> q = kinematics::SolveNearest(config_.model, flange, accepted_);
  if (!q.ok() && q.status() != Status::kSingular) {
    // Refused: the pipeline still moves on, holding.
    static_cast<void>(Command(accepted_));
    ++refused_;
    return q.status();
  }
  return Command(q.value());
}

Iso3 ArmSim::FlangePose() const { return kinematics::Flange(config_.model, q_); }

void ArmSim::Step(double dt) {
  if (!(dt > 0.0)) return;
  for (int i = 0; i < kinematics::kJoints; ++i) {
    const double vmax = config_.max_velocity(i);
    const double amax = config_.max_acceleration(i);
    double v = (setpoint_(i) - q_(i)) / std::fmax(config_.servo_time_constant_s, dt);
    v = std::fmax(-vmax, std::fmin(vmax, v));
    const double dv = std::fmax(-amax * dt, std::fmin(amax * dt, v - qd_(i)));
    qd_(i) += dv;
    q_(i) += qd_(i) * dt;
  }
}

JointVector ArmSim::Feedback() {
  if (config_.encoder_noise_rad <= 0.0) return q_;
  JointVector q = q_;
  for (int i = 0; i < kinematics::kJoints; ++i)
    q(i) += random_.Normal(0.0, config_.encoder_noise_rad);
  return q;
}

}  // namespace tactus::sim
