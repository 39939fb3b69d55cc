#include "firmware/core/teleop/teleop_skill.h"

#include <cmath>

namespace tactus::teleop {

Status TeleopConfig::Validate() const {
  const bool ok = std::isfinite(stale_s) && stale_s > 0.0 && std::isfinite(max_speed) &&
                  max_speed > 0.0 && std::isfinite(workspace_margin) && workspace_margin >= 0.0 &&
                  std::isfinite(tracking_time_s) && tracking_time_s > 0.0;
  return ok ? Status::kOk : Status::kInvalidArgument;
}

Status TeleopSkill::Configure(const TeleopConfig& config, const Vec3& workspace_lower,
                              const Vec3& workspace_upper) {
  if (config.Validate() != Status::kOk) return Status::kInvalidArgument;
  const Vec3 lower = workspace_lower + Vec3::Constant(config.workspace_margin);
  const Vec3 upper = workspace_upper - Vec3::Constant(config.workspace_margin);
  if (!lower.allFinite() || !upper.allFinite() || (lower.array() >= upper.array()).any())
    return Status::kInvalidArgument;
  config_ = config;
  lower_ = lower;
  upper_ = upper;
  return Status::kOk;
}

void TeleopSkill::Start(const Vec3& tip, std::uint64_t now_ns, const Vec3& tilt) {
  target_ = tip.cwiseMax(lower_).cwiseMin(upper_);
  tilt_ = tilt.allFinite() ? tilt : Vec3(Vec3::Zero());
  last_ns_ = now_ns;
  have_target_ = false;
  stale_ = true;
  stale_cycles_ = 0;
  rejected_ = 0;
  clamped_ = 0;
}

void TeleopSkill::Offer(const Vec3& target, std::uint64_t now_ns, const Vec3& tilt) {
  if (!target.allFinite() || !tilt.allFinite()) {
    ++rejected_;
    return;
  }
  const Vec3 held = target.cwiseMax(lower_).cwiseMin(upper_);
  if (held != target) ++clamped_;
  target_ = held;
  tilt_ = tilt;
  last_ns_ = now_ns;
  have_target_ = true;
}

explore::ExplorerOutputs TeleopSkill::Update(std::uint64_t now_ns, bool rezeroing,
                                             const Vec3& commanded, const Vec3& commanded_tilt) {
  explore::ExplorerOutputs out;
  out.tilt = commanded_tilt;  // a hold holds the tool's turn too
  if (rezeroing) return out;  // hold
  const double age_s = static_cast<double>(now_ns - last_ns_) * 1e-9;
  stale_ = !have_target_ || now_ns < last_ns_ || age_s > config_.stale_s;
  if (stale_) {
    ++stale_cycles_;
    out.mode = explore::MotionMode::kHold;
    return out;
  }
  Vec3 v = (target_ - commanded) / config_.tracking_time_s;
  const double speed = v.norm();
  if (speed > config_.max_speed) v *= config_.max_speed / speed;
  out.mode = explore::MotionMode::kVelocity;
  out.target = v.allFinite() ? v : Vec3(Vec3::Zero());
  out.tilt = tilt_;
  return out;
}

}  // namespace tactus::teleop
