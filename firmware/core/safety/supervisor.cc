#include "firmware/core/safety/supervisor.h"

#include <cmath>

namespace tactus::safety {

const char* TripName(Trip t) {
  switch (t) {
    case Trip::kNone:
      return "none";
    case Trip::kForceLimit:
      return "force_limit";
    case Trip::kWorkspace:
      return "workspace";
    case Trip::kSpeed:
      return "speed";
    case Trip::kAcceleration:
      return "acceleration";
    case Trip::kFtTimeout:
      return "ft_timeout";
    case Trip::kArmTimeout:
      return "arm_timeout";
    case Trip::kLinkTimeout:
      return "link_timeout";
    case Trip::kNotFinite:
      return "not_finite";
    case Trip::kSensorFault:
      return "sensor_fault";
    case Trip::kArmRefused:
      return "arm_refused";
    case Trip::kUnreachable:
      return "unreachable";
    case Trip::kCommanded:
      return "commanded";
    case Trip::kTrapped:
      return "trapped";
    case Trip::kNoTransition:
      return "no_transition";
  }
  return "unknown";
}

Status SupervisorLimits::Validate() const {
  if (!std::isfinite(force_limit_n) || !std::isfinite(speed_limit) ||
      !std::isfinite(acceleration_limit) || !workspace_lower.allFinite() ||
      !workspace_upper.allFinite() || !std::isfinite(table_z)) {
    return Status::kNotFinite;
  }
  if (force_limit_n <= 0.0 || force_limit_n > kMaxForceLimitN || speed_limit <= 0.0 ||
      speed_limit > kMaxSpeedLimit || acceleration_limit <= 0.0 ||
      acceleration_limit > kMaxAccelerationLimit ||
      (workspace_upper - workspace_lower).minCoeff() <= 0.0 || ft_timeout_ns == 0 ||
      ft_timeout_ns > kMaxWatchdogNs || arm_timeout_ns == 0 || arm_timeout_ns > kMaxWatchdogNs ||
      link_timeout_ns > kMaxWatchdogNs) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

Status Supervisor::SetLimits(const SupervisorLimits& limits) {
  const Status s = limits.Validate();
  if (s == Status::kOk) limits_ = limits;
  return s;
}

Trip Supervisor::Evaluate(const SupervisorInputs& in) const {
  if (!in.inputs_finite || !std::isfinite(in.force_n)) return Trip::kNotFinite;
  if (in.force_n > limits_.force_limit_n) return Trip::kForceLimit;
  if (in.sensor_fault) return Trip::kSensorFault;
  if (in.now_ns > in.last_ft_ns + limits_.ft_timeout_ns) return Trip::kFtTimeout;
  if (in.now_ns > in.last_arm_ns + limits_.arm_timeout_ns) return Trip::kArmTimeout;
  if (limits_.link_timeout_ns > 0 && in.now_ns > in.last_link_ns + limits_.link_timeout_ns)
    return Trip::kLinkTimeout;
  return Trip::kNone;
}

Trip Supervisor::Check(const SupervisorInputs& in) {
  Latch(Evaluate(in));
  return trip_;
}

Status ToolCapsule::Validate() const {
  if (!std::isfinite(tip_radius) || !std::isfinite(shaft_radius)) return Status::kNotFinite;
  if (tip_radius < 0.0 || shaft_radius < 0.0) return Status::kInvalidArgument;
  return Status::kOk;
}

Status Supervisor::SetTool(const ToolCapsule& tool) {
  const Status s = tool.Validate();
  if (s == Status::kOk) tool_ = tool;
  return s;
}

bool Supervisor::BelowTable(const MotionCheck& m) const {
  // The capsule's lowest point is at one of its ends.
  return std::fmin(m.position.z() - tool_.tip_radius, m.tool_end.z() - tool_.shaft_radius) <
         limits_.table_z;
}

Trip Supervisor::CheckMotion(const MotionCheck& m) {
  const auto outside = [this](const Vec3& p) {
    return (p - limits_.workspace_lower).minCoeff() < 0.0 ||
           (limits_.workspace_upper - p).minCoeff() < 0.0;
  };
  Trip t = Trip::kNone;
  if (!m.position.allFinite() || !m.velocity.allFinite() || !m.acceleration.allFinite() ||
      (m.has_tool_end && !m.tool_end.allFinite())) {
    t = Trip::kNotFinite;
  } else if (outside(m.position) || (m.has_tool_end && (outside(m.tool_end) || BelowTable(m)))) {
    t = Trip::kWorkspace;
  } else if (m.velocity.norm() > limits_.speed_limit * (1.0 + 1e-9)) {
    t = Trip::kSpeed;
  } else if (m.acceleration.norm() > limits_.acceleration_limit * (1.0 + 1e-9)) {
    t = Trip::kAcceleration;
  }
  Latch(t);
  return trip_;
}

Status Supervisor::Reset(const SupervisorInputs& now) {
  if (Evaluate(now) != Trip::kNone) return Status::kBusy;
  trip_ = Trip::kNone;
  return Status::kOk;
}

}  // namespace tactus::safety
