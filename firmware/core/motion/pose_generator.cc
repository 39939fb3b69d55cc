#include "firmware/core/motion/pose_generator.h"

#include <algorithm>

namespace tactus::motion {
namespace {
// Two plans this close in time arrive together (the generator's own tolerance).
constexpr double kSameTimeS = 1e-9;

Sync Weaker(Sync a, Sync b) {
  return static_cast<Sync>(std::max(static_cast<int>(a), static_cast<int>(b)));
}
}  // namespace

Status PoseGenerator::SetLimits(const Limits& tip, const Limits& tilt) {
  if (!tip.Valid() || !tilt.Valid()) return Status::kInvalidArgument;
  std::array<Limits, 3> limits;
  limits.fill(tip);
  static_cast<void>(tip_.SetLimits(limits));
  limits.fill(tilt);
  static_cast<void>(tilt_.SetLimits(limits));
  return Status::kOk;
}

bool PoseGenerator::AtRest(const MotionState<3>& s, const Vec3& target) {
  return (s.position.array() == target.array()).all() && (s.velocity.array() == 0.0).all() &&
         (s.acceleration.array() == 0.0).all();
}

void PoseGenerator::SetTip(const Step3& tip, PoseStep& out) {
  out.next.tip = tip.next;
  out.status = tip.status;
  out.braking = tip.braking;
  out.sync = tip.sync;
  out.remaining_s = tip.remaining_s;
}

void PoseGenerator::SetTilt(const Step3& tilt, PoseStep& out) {
  out.next.tilt = tilt.next;
  if (out.status == Status::kOk) out.status = tilt.status;
  out.braking = out.braking || tilt.braking;
  out.sync = Weaker(out.sync, tilt.sync);
  out.remaining_s = std::fmax(out.remaining_s, tilt.remaining_s);
}

double PoseGenerator::TiltTo(const MotionState<3>& current, const Vec3& tilt, double dt,
                             PoseStep& out) {
  if (AtRest(current, tilt)) {
    out.next.tilt = current;
    return 0.0;
  }
  const Step3 turn = tilt_.ToPosition(current, tilt, dt);
  SetTilt(turn, out);
  return turn.remaining_s;
}

void PoseGenerator::ToPose(const PoseState& current, const Vec3& tip, const Vec3& tilt, double dt,
                           PoseStep& out) {
  SetTip(tip_.ToPosition(current.tip, tip, dt), out);
  if (AtRest(current.tilt, tilt)) {
    out.next.tilt = current.tilt;
    return;
  }
  Step3 turn = tilt_.ToPosition(current.tilt, tilt, dt);
  if (!AtRest(current.tip, tip)) {
    // Both move: the faster one takes the slower one's time.
    const double move_s = out.remaining_s;
    if (move_s < turn.remaining_s - kSameTimeS) {
      SetTip(tip_.ToPositionIn(current.tip, tip, turn.remaining_s, dt), out);
    }
    // The tip can come out longer than asked (a braking tip cannot take every longer time:
    // jerk_profile.h); the turn then takes the tip's time.
    if (turn.remaining_s < out.remaining_s - kSameTimeS) {
      turn = tilt_.ToPositionIn(current.tilt, tilt, out.remaining_s, dt);
    }
    if (std::fabs(out.remaining_s - turn.remaining_s) > kSameTimeS) out.sync = Sync::kPartial;
  }
  SetTilt(turn, out);
}

void PoseGenerator::ToVelocity(const PoseState& current, const Vec3& velocity, const Vec3& tilt,
                               double dt, PoseStep& out) {
  SetTip(tip_.ToVelocity(current.tip, velocity, dt), out);
  static_cast<void>(TiltTo(current.tilt, tilt, dt, out));
}

void PoseGenerator::Brake(const PoseState& current, double dt, PoseStep& out) {
  SetTip(tip_.Brake(current.tip, dt), out);
  SetTilt(tilt_.Brake(current.tilt, dt), out);
}

}  // namespace tactus::motion
