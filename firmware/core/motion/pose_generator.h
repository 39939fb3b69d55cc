// The tool's pose for the trajectory generator: the tip centre's position (m, world) and the
// tool's tilt (rad): a rotation vector in the world frame applied to the orientation the
// controller holds the tool in at rest (R = Exp(tilt) * R_home). Each is a jerk-limited 3-DoF
// generator of its own (trajectory_generator.h), and the two are synchronised: a position move
// and a tilt planned together arrive together, the faster one stretched to the slower one's
// time. The tilt turns the tool about the tip centre: the tip does not move when only the
// tilt changes, so the contact solver's sphere stays where the position says.
//
// The tilt's rate bounds the tool's angular velocity, |w| <= |d tilt / dt| (the exponential
// map's Jacobian has singular values 1 and 2 sin(t/2) / t <= 1), so the angular limits bound
// the tool's turn as well.
//
// With the tilt at rest on its target the position is its own generator's, bit for bit: a tool
// held at one orientation moves exactly as a 3-DoF generator moves it.
#pragma once

#include "common/math.h"
#include "firmware/core/motion/trajectory_generator.h"

namespace tactus::motion {

struct PoseState {
  MotionState<3> tip;   // the tip centre, m, world
  MotionState<3> tilt;  // rad, a rotation vector (world) on the home orientation
  bool AllFinite() const { return tip.AllFinite() && tilt.AllFinite(); }
};

struct PoseStep {
  PoseState next;               // the state dt after the current one
  Status status = Status::kOk;  // kNotFinite when either part rejected its input (and brakes)
  Sync sync = Sync::kPhase;     // the weaker of the two parts' and of their synchronisation
  bool braking = false;
  double remaining_s = 0.0;  // to the later of the two targets
};

class PoseGenerator {
 public:
  // kInvalidArgument (limits unchanged) unless both are valid. Per axis: the tip's in m, the
  // tilt's in rad.
  Status SetLimits(const Limits& tip, const Limits& tilt);
  // The tip's speed cap on position moves (TrajectoryGenerator::SetSpeedCap).
  void SetSpeedCap(double cap) { tip_.SetSpeedCap(cap); }
  // The tilt's rate cap (rad/s, its rotation vector's; 0: none), on every turn.
  void SetTurnCap(double cap) { tilt_.SetSpeedCap(cap); }
  // The tilt at rest exactly on `tilt`: a step to it plans nothing and reads no turn cap.
  static bool TiltAtRest(const PoseState& current, const Vec3& tilt) {
    return AtRest(current.tilt, tilt);
  }

  // Each writes its step into `out` (a returned ~230-byte step costs the M7's control step a
  // copy of it); `out` must not be `current`'s storage.
  // Both to their targets at rest, arriving together.
  void ToPose(const PoseState& current, const Vec3& tip, const Vec3& tilt, double dt,
              PoseStep& out);
  // The tip to a velocity (the guarded moves, the follow), the tilt to its target in its own
  // time (it turns while the tip slides).
  void ToVelocity(const PoseState& current, const Vec3& velocity, const Vec3& tilt, double dt,
                  PoseStep& out);
  // Both to rest.
  void Brake(const PoseState& current, double dt, PoseStep& out);

 private:
  using Step3 = MotionStep<3>;
  // At rest on `target` (exactly: nothing left to plan).
  static bool AtRest(const MotionState<3>& s, const Vec3& target);
  // The tilt's step to `tilt` into `out` (its state kept as it is when it is at rest there);
  // its remaining time.
  double TiltTo(const MotionState<3>& current, const Vec3& tilt, double dt, PoseStep& out);
  // The tip's step into `out` (its status, sync and time with it), then the tilt's joined in.
  static void SetTip(const Step3& tip, PoseStep& out);
  static void SetTilt(const Step3& tilt, PoseStep& out);

  TrajectoryGenerator<3> tip_;
  TrajectoryGenerator<3> tilt_;
};

}  // namespace tactus::motion
