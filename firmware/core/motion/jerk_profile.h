// One degree of freedom of the trajectory generator: a time-optimal, jerk-limited
// profile from any state (p, v, a) to a target position at rest, or to a target velocity.
//
// A time-optimal profile has jerk +-j or 0 on at most 7 segments. Mostly its velocity peak
// vp is reached with a = 0, and it is
//   a velocity change (v0, a0) -> (vp, 0)   at most 3 segments: ramp, hold at +-a_max, ramp
//   a cruise at vp                          (only when vp is the velocity limit)
//   a velocity change (vp, 0) -> (0, 0)     3 segments
// The displacement grows monotonically with vp, so the minimum-time vp is a root of a
// monotone function, found by safeguarded regula falsi. The one exception is a start that
// is braking towards a target between its two stops (braking harder at once falls short,
// letting the acceleration come to zero first overshoots): there the velocity has no peak
// and the profile is one braking pulse (release the brake, brake harder, release to rest),
// whose release time is the root of a monotone function instead; the family above would
// need two pulses there. A longer, prescribed duration (to finish with other axes) lowers
// |vp| and lengthens the cruise. A state outside the limits (|v| > v_max, |a| > a_max)
// brakes into them within the first ramp.
#pragma once

#include <array>
#include <cstdint>

#include "common/status.h"

namespace tactus::motion {

struct Limits {
  double velocity = 0.1;      // > 0
  double acceleration = 0.5;  // > 0
  double jerk = 5.0;          // > 0
  bool Valid() const;
};

struct State {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
};

// A constant-jerk segment, with the acceleration (and, at the end of a velocity change,
// the velocity) it ends on as planned: evaluation pins them at the boundary instead of
// carrying the rounding of the integration into the next segment (over a long cruise a
// 1e-15 m/s^2 residue would grow to centimetres).
struct Segment {
  double duration = 0.0;
  double jerk = 0.0;
  double end_acceleration = 0.0;
  bool pins_velocity = false;
  double end_velocity = 0.0;
  bool pins_position = false;  // the last segment of a position profile ends on the target
  double end_position = 0.0;
};

// The time-optimal velocity change (v0, a0) -> (v1, 0): jerk j1 for t1 to the peak
// acceleration a_peak, held for t2, jerk j3 for t3 back to zero acceleration.
struct VelocityChange {
  double t1 = 0, j1 = 0, t2 = 0, a_peak = 0, t3 = 0, j3 = 0;
  double Duration() const { return t1 + t2 + t3; }
};

class Profile {
 public:
  static constexpr int kMaxSegments = 8;

  // The time-optimal profile from `start` to rest at `target`. `hint`: the cruise velocity
  // of the previous cycle's plan, when re-planning (speeds the root search; never changes
  // the answer beyond rounding).
  static Result<Profile> ToPosition(const State& start, double target, const Limits& limits,
                                    double hint = kNoHint);
  // The profile from `start` to rest at `target` taking exactly `duration` (>= the
  // minimum); kInvalidArgument when no profile of this family has that duration.
  // `fastest`: ToPosition's result for the same input, if the caller has it; `hint`: the
  // previous cycle's cruise velocity (of the stretched profile).
  static Result<Profile> ToPositionIn(const State& start, double target, const Limits& limits,
                                      double duration, const Profile* fastest = nullptr,
                                      double hint = kNoHint);
  static constexpr double kNoHint = -1e300;

  // The same two, planned into `out` (no copy of the ~360-byte profile: the generator's hot
  // path). On failure `out` holds a finite profile (the fastest, or an empty one).
  static Status PlanPosition(const State& start, double target, const Limits& limits, double hint,
                             Profile& out);
  static Status PlanPositionIn(const State& start, double target, const Limits& limits,
                               double duration, const Profile& fastest, double hint, Profile& out);
  // The shortest duration that PlanPositionIn can stretch `fastest` (PlanPosition's result
  // for the same input) to: its own duration, except for a one-pulse brake, whose longer
  // profiles begin at the two-pulse family's fastest (1e300 when there is none), which is
  // planned into `scratch` (not on the stack: the M7's control step has a stack bound).
  static double StretchFrom(const State& start, double target, const Limits& limits,
                            const Profile& fastest, Profile& scratch);
  // The shortest duration from `duration` on that PlanPositionIn can stretch `fastest` to:
  // past a one-pulse brake's blocked times (StretchFrom), and past those where slowing to a
  // lower cruise velocity would carry the axis beyond the target before it can stop
  // (profile_stretch.cc). 1e300 when none is found. `scratch` as for StretchFrom.
  static double NextStretch(const State& start, double target, const Limits& limits,
                            const Profile& fastest, double duration, Profile& scratch);
  // The time-optimal profile from `start` to `velocity` with zero acceleration.
  static Result<Profile> ToVelocity(const State& start, double velocity, const Limits& limits);

  double duration() const { return duration_; }
  int segments() const { return count_; }
  const Segment& segment(int i) const { return segments_[static_cast<std::size_t>(i)]; }
  const State& start() const { return start_; }
  // The state at time t (clamped to [0, duration]; past the end it coasts at the final
  // velocity, which is zero for a position profile).
  State At(double t) const;
  State End() const { return At(duration_); }
  // Peak magnitudes over the whole profile (exact: checked at every segment boundary and
  // at the velocity extremum inside each segment).
  double PeakVelocity() const;
  double PeakAcceleration() const;
  // The cruise velocity of a position profile (its velocity at the peak; 0 for a one-pulse
  // brake, which has none).
  double peak_velocity_target() const { return cruise_velocity_; }
  // Whether this is the one-pulse brake (no velocity peak; see the top of this file).
  bool one_pulse() const { return one_pulse_; }

 private:
  void Push(double duration, double jerk, double end_acceleration);
  void PinVelocity(double velocity);
  void PinPosition(double position);
  void AppendVelocityChange(double v0, double a0, double v1, const Limits& limits);
  void AppendChange(const VelocityChange& c, double v1);
  // The segments of a position plan from the mirrored start `s` (mirror m = +-1): change to
  // vp, cruise, stop; mirrored back and pinned on the target.
  void Build(const VelocityChange& up, double vp, double cruise, double m, double target,
             const Limits& limits);
  // The one-pulse brake from the mirrored start `s`: release for `release` s, then brake to
  // rest; mirrored back and pinned on the target.
  void BuildOnePulse(const State& s, double release, double m, double target, const Limits& limits);
  void Mirror(double m);
  // PlanPosition, with the one-pulse brake allowed or not (the stretch's two-pulse family).
  static Status Plan(const State& start, double target, const Limits& limits, double hint,
                     bool one_pulse, Profile& out);
  // The stretched profile of PlanPositionIn once its cruise velocity `vp` is known.
  static Status FinishIn(const State& start, double target, const Limits& limits, double duration,
                         double vp, Profile& out);

  State start_;
  std::array<Segment, kMaxSegments> segments_{};
  int count_ = 0;
  double duration_ = 0.0;
  double cruise_velocity_ = 0.0;
  bool one_pulse_ = false;
};

// Advances a state by `t` under constant jerk (exact cubic integration). Inline: the root
// searches of both the minimum-time plan and the stretch evaluate it in their inner loops.
inline State Integrate(const State& s, double jerk, double t) {
  return {s.position + t * (s.velocity + t * (s.acceleration / 2.0 + t * jerk / 6.0)),
          s.velocity + t * (s.acceleration + t * jerk / 2.0), s.acceleration + t * jerk};
}

}  // namespace tactus::motion
