// The online trajectory generator: N degrees of freedom, re-planned from the current state
// every cycle (so a moving target or a measured state is followed), third order (jerk
// limited), time-optimal, synchronised.
//
//   position mode  to a target position at rest. When the current velocity and
//                  acceleration are parallel to the displacement (a start from rest, or
//                  a re-plan of a straight move) all axes move on the straight line,
//                  scaled copies of one profile whose limits are the tightest the line
//                  allows ("phase" synchronisation). Otherwise every axis takes the
//                  slowest axis's minimum time ("time" synchronisation); where that
//                  duration is blocked for an axis (slowing down would carry it past its
//                  target first), the common time moves to the end of that axis's blocked
//                  interval. Only where no end is found does an axis keep its own minimum
//                  time, and the step says so (Sync::kPartial).
//   velocity mode  to a target velocity with zero acceleration, on a straight line in
//                  velocity space when the acceleration is parallel to the change; a
//                  target above an axis's limit is scaled down as a whole, keeping its
//                  direction (for guarded moves and tangent following).
//
// Never NaN: a non-finite target or state gives a status and a jerk-limited brake from the
// last good output.
//
// A position plan is kept while it is being followed: when the target, the cycle and the
// limits are those of the last call and the current state is exactly that call's output,
// the remaining part of the last plan is the time-optimal plan from here (the remainder of
// a time-optimal, synchronised profile is one), so it is sampled one cycle further instead
// of solved again. Any other state (a measured one, a refused command), target or mode
// plans afresh.
#pragma once

#include <array>

#include "common/math.h"
#include "firmware/core/motion/jerk_profile.h"

namespace tactus::motion {

enum class Sync : std::uint8_t { kPhase, kTime, kPartial };

template <int N>
struct MotionState {
  using Vec = Eigen::Matrix<double, N, 1>;
  Vec position = Vec::Zero();
  Vec velocity = Vec::Zero();
  Vec acceleration = Vec::Zero();
  bool AllFinite() const {
    return position.allFinite() && velocity.allFinite() && acceleration.allFinite();
  }
};

template <int N>
struct MotionStep {
  MotionState<N> next;          // the state dt after the current one
  Status status = Status::kOk;  // kOk, kNotFinite (input rejected, braking)
  Sync sync = Sync::kPhase;
  bool braking = false;      // the fallback brake produced `next`
  double remaining_s = 0.0;  // time left to the target (from the current state)
};

template <int N>
class TrajectoryGenerator {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using State = MotionState<N>;
  using Step = MotionStep<N>;
  static constexpr std::size_t kAxes = static_cast<std::size_t>(N);

  TrajectoryGenerator() {
    limits_.fill(Limits{});
    hint_vp_.fill(Profile::kNoHint);
    prev_vp_.fill(Profile::kNoHint);
    hint_slowed_.fill(Profile::kNoHint);
  }

  // kInvalidArgument (limits unchanged) unless every axis's limits are valid.
  Status SetLimits(const std::array<Limits, kAxes>& limits) {
    for (const Limits& l : limits) {
      if (!l.Valid()) return Status::kInvalidArgument;
    }
    limits_ = limits;
    kept_.valid = false;
    return Status::kOk;
  }
  const std::array<Limits, kAxes>& limits() const { return limits_; }

  // A speed cap on position plans, along their line (or per axis when the plan is not a
  // line), below the limits; 0 or less removes it. A change drops the plan being followed;
  // set it while at rest (a plan from rest at the cap is the closed form).
  void SetSpeedCap(double cap) {
    const double c = cap > 0.0 && std::isfinite(cap) ? cap : 1e300;
    if (c != speed_cap_) kept_.valid = false;
    speed_cap_ = c;
  }
  double speed_cap() const { return speed_cap_ < 1e300 ? speed_cap_ : 0.0; }

  Step ToPosition(const State& current, const Vec& target, double dt) {
    if (!current.AllFinite() || !target.allFinite() || !std::isfinite(dt))
      return BrakeStep(current, dt, true);
    if (kept_.valid && Same(current, kept_.next) &&
        (target.array() == kept_.target.array()).all() && dt == kept_.dt) {
      return FollowKept();
    }
    kept_.valid = false;
    const Vec delta = target - current.position;
    Vec direction;
    if (LineThrough(current, delta, direction)) {
      const Limits line = CappedLineLimits(direction);
      const State along = Project(current, direction);
      if (Profile::PlanPosition(StateOf(along, 0), delta.dot(direction), line, hint_line_,
                                fastest_[0]) == Status::kOk) {
        hint_line_ = fastest_[0].peak_velocity_target();
        StartKeeping(current, target, dt, true, direction, Sync::kPhase);
        return Remember(Finish(current, direction, fastest_[0], dt, Sync::kPhase));
      }
    }
    return TimeSynced(current, target, dt, 0.0, true);
  }

  // As ToPosition, but taking at least `duration` s to the target (to finish together with
  // another generator: the tool's orientation with its position). A start on the straight
  // line stays on it; otherwise every axis takes the longer of `duration` and the slowest
  // axis's minimum. Plans afresh every call (nothing is kept). A duration at or below the
  // minimum is ToPosition's plan.
  Step ToPositionIn(const State& current, const Vec& target, double duration, double dt) {
    kept_.valid = false;
    if (!current.AllFinite() || !target.allFinite() || !std::isfinite(dt) ||
        !std::isfinite(duration))
      return BrakeStep(current, dt, true);
    const Vec delta = target - current.position;
    Vec direction;
    if (LineThrough(current, delta, direction)) {
      const Limits line = CappedLineLimits(direction);
      const State along = Project(current, direction);
      const motion::State start = StateOf(along, 0);
      const double length = delta.dot(direction);
      if (Profile::PlanPosition(start, length, line, hint_line_, fastest_[0]) == Status::kOk) {
        if (fastest_[0].duration() >= duration - 1e-9)
          return Finish(current, direction, fastest_[0], dt, Sync::kPhase);
        if (Profile::PlanPositionIn(start, length, line, duration, fastest_[0], Profile::kNoHint,
                                    slowed_[0]) == Status::kOk)
          return Finish(current, direction, slowed_[0], dt, Sync::kPhase);
        // A duration the line cannot take (a one-pulse brake's, or one that would carry it
        // past the target first): it takes the end of that blocked interval (at least
        // `duration`, as asked).
        const double from =
            Profile::NextStretch(start, length, line, fastest_[0], duration, slowed_[0]);
        if (from > duration && from < 1e300 &&
            Profile::PlanPositionIn(start, length, line, from, fastest_[0], Profile::kNoHint,
                                    slowed_[0]) == Status::kOk)
          return Finish(current, direction, slowed_[0], dt, Sync::kPhase);
        // A line that cannot take that long (it would first have to overshoot) keeps its
        // own minimum time, and says so.
        return Finish(current, direction, fastest_[0], dt, Sync::kPartial);
      }
    }
    return TimeSynced(current, target, dt, duration, false);
  }

  Step ToVelocity(const State& current, const Vec& velocity, double dt) {
    kept_.valid = false;  // VelocityStep plans into the profiles a kept plan uses
    if (!current.AllFinite() || !velocity.allFinite() || !std::isfinite(dt))
      return BrakeStep(current, dt, true);
    // Scale the whole target down to the tightest axis limit: its direction is kept.
    double scale = 1.0;
    for (int i = 0; i < N; ++i) {
      const double v = std::fabs(velocity(i));
      if (v > limits_[Idx(i)].velocity) scale = std::fmin(scale, limits_[Idx(i)].velocity / v);
    }
    return VelocityStep(current, velocity * scale, dt);
  }

  // The jerk-limited brake to rest from `current` (or, if it is not finite, from the last
  // good output).
  Step Brake(const State& current, double dt) {
    kept_.valid = false;
    return BrakeStep(current, dt, false);
  }
  // Whether the last ToPosition followed a kept plan (for tests and cost figures).
  bool followed_kept_plan() const { return followed_; }

 private:
  static std::size_t Idx(int i) { return static_cast<std::size_t>(i); }
  Limits Capped(int i) const {
    Limits l = limits_[Idx(i)];
    l.velocity = std::fmin(l.velocity, speed_cap_);
    return l;
  }
  // The last two cycles' roots continued one cycle (the root of an axis that is not on its
  // own fastest profile drifts smoothly), or the last one alone.
  double Extrapolated(int i) const {
    const double r1 = hint_vp_[Idx(i)], r0 = prev_vp_[Idx(i)];
    if (r1 == Profile::kNoHint || r0 == Profile::kNoHint) return r1;
    return 2.0 * r1 - r0;
  }
  static motion::State StateOf(const State& s, int i) {
    return {s.position(i), s.velocity(i), s.acceleration(i)};
  }
  static State Project(const State& s, const Vec& u) {
    State out;
    out.position(0) = 0.0;
    out.velocity(0) = s.velocity.dot(u);
    out.acceleration(0) = s.acceleration.dot(u);
    return out;
  }

  // True (with the unit direction) when velocity and acceleration are parallel to delta.
  // The angle allowed includes how well the direction itself is known: near the target
  // the rounding of the positions (~1e-16 of their size) is a large part of delta.
  static bool LineThrough(const State& s, const Vec& delta, Vec& direction) {
    const double length = delta.norm();
    if (!(length > 0.0)) return false;
    direction = delta / length;
    const double angle = 1e-10 + 1e-15 * (1.0 + s.position.norm()) / length;
    const Vec v_off = s.velocity - s.velocity.dot(direction) * direction;
    const Vec a_off = s.acceleration - s.acceleration.dot(direction) * direction;
    return v_off.norm() <= angle * s.velocity.norm() + 1e-15 &&
           a_off.norm() <= angle * s.acceleration.norm() + 1e-15;
  }

  Limits LineLimits(const Vec& u) const {
    Limits line{1e300, 1e300, 1e300};
    for (int i = 0; i < N; ++i) {
      const double c = std::fabs(u(i));
      if (c <= 0.0) continue;
      line.velocity = std::fmin(line.velocity, limits_[Idx(i)].velocity / c);
      line.acceleration = std::fmin(line.acceleration, limits_[Idx(i)].acceleration / c);
      line.jerk = std::fmin(line.jerk, limits_[Idx(i)].jerk / c);
    }
    return line;
  }

  // The line's limits with the position plans' speed cap.
  Limits CappedLineLimits(const Vec& u) const {
    Limits line = LineLimits(u);
    line.velocity = std::fmin(line.velocity, speed_cap_);
    return line;
  }

  Step Finish(const State& current, const Vec& u, const Profile& p, double dt, Sync sync) {
    Step step;
    const motion::State s = p.At(dt);
    step.next.position = current.position + u * s.position;
    step.next.velocity = u * s.velocity;
    step.next.acceleration = u * s.acceleration;
    step.sync = sync;
    step.remaining_s = p.duration();
    return Keep(step);
  }

  void Sample(const std::array<const Profile*, kAxes>& profiles, double dt, Step& step) const {
    for (int i = 0; i < N; ++i) {
      const motion::State s = profiles[Idx(i)]->At(dt);
      step.next.position(i) = s.position;
      step.next.velocity(i) = s.velocity;
      step.next.acceleration(i) = s.acceleration;
    }
  }

  Step VelocityStep(const State& current, const Vec& velocity, double dt) {
    const Vec change = velocity - current.velocity;
    const double length = change.norm();
    if (length > 0.0) {
      const Vec u = change / length;
      const Vec a_off = current.acceleration - current.acceleration.dot(u) * u;
      if (a_off.norm() <= 1e-12 * (1.0 + current.acceleration.norm())) {
        Limits line = LineLimits(u);
        line.velocity = 1e300;  // the target is already within every axis's limit
        const motion::State start{0.0, 0.0, current.acceleration.dot(u)};
        const Profile p = Profile::ToVelocity(start, length, line).value();
        Step step;
        const motion::State s = p.At(dt);
        step.next.position = current.position + current.velocity * dt + u * s.position;
        step.next.velocity = current.velocity + u * s.velocity;
        step.next.acceleration = u * s.acceleration;
        step.sync = Sync::kPhase;
        step.remaining_s = p.duration();
        return Keep(step);
      }
    }
    std::array<const Profile*, kAxes> profiles;
    Step step;
    step.sync = Sync::kPartial;
    for (int i = 0; i < N; ++i) {
      fastest_[Idx(i)] =
          Profile::ToVelocity(StateOf(current, i), velocity(i), limits_[Idx(i)]).value();
      profiles[Idx(i)] = &fastest_[Idx(i)];
      step.remaining_s = std::fmax(step.remaining_s, fastest_[Idx(i)].duration());
    }
    Sample(profiles, dt, step);
    return Keep(step);
  }

  // The common duration from `slowest` on that every axis can be stretched to: an axis on a
  // one-pulse brake cannot take a time between its own and its two-pulse family's fastest,
  // so a common time in there moves to the end of that interval (each axis moves it at
  // most once, and only later).
  double PastBlockedTimes(const State& current, const Vec& target, double slowest);

  // Every axis on its own profile, the faster ones stretched to the slowest's time (or to
  // `at_least`, if longer); `keep`: the plan is kept for the next cycles.
  Step TimeSynced(const State& current, const Vec& target, double dt, double at_least, bool keep);

  // The brake to rest. Its status is kNotFinite when it stands in for rejected input (or
  // the state itself is not finite, so it brakes from the last good output), else kOk.
  Step BrakeStep(const State& current, double dt, bool input_rejected) {
    const bool state_ok = current.AllFinite();
    const State from = state_ok ? current : last_;
    const double step_dt = std::isfinite(dt) && dt > 0.0 ? dt : 0.0;
    Step step = VelocityStep(from, Vec::Zero(), step_dt);
    step.braking = true;
    step.status = input_rejected || !state_ok ? Status::kNotFinite : Status::kOk;
    return step;
  }

  Step Keep(const Step& step) {
    if (step.next.AllFinite()) last_ = step.next;
    return step;
  }

  static bool Same(const State& a, const State& b) {
    return (a.position.array() == b.position.array()).all() &&
           (a.velocity.array() == b.velocity.array()).all() &&
           (a.acceleration.array() == b.acceleration.array()).all();
  }

  // A fresh plan from `start`: what FollowKept needs to sample it later.
  void StartKeeping(const State& start, const Vec& target, double dt, bool line,
                    const Vec& direction, Sync sync) {
    kept_.valid = true;
    kept_.start = start;
    kept_.target = target;
    kept_.dt = dt;
    kept_.cycles = 1;
    kept_.line = line;
    kept_.direction = direction;
    kept_.sync = sync;
    followed_ = false;
  }
  Step Remember(const Step& step) {
    kept_.next = step.next;
    return step;
  }

  // One cycle further along the kept plan (the cycle count times dt: no summed rounding).
  Step FollowKept() {
    ++kept_.cycles;
    const double t = static_cast<double>(kept_.cycles) * kept_.dt;
    Step step;
    if (kept_.line) {
      step = Finish(kept_.start, kept_.direction, fastest_[0], t, kept_.sync);
    } else {
      Sample(kept_.profiles, t, step);
      step.sync = kept_.sync;
      step.remaining_s = kept_.duration;
      step = Keep(step);
    }
    step.remaining_s = std::fmax(0.0, step.remaining_s - t);
    followed_ = true;
    kept_.next = step.next;
    return step;
  }

  std::array<Limits, kAxes> limits_;
  double speed_cap_ = 1e300;  // position plans' speed cap (1e300: none)
  State last_;
  // The previous cycles' roots, per axis: warm starts for the re-plan (never decisive).
  // hint_vp_, prev_vp_: the fastest profile's cruise velocity one and two cycles ago;
  // hint_slowed_: the stretched profile's, one cycle ago.
  std::array<double, kAxes> hint_vp_;
  std::array<double, kAxes> prev_vp_;
  std::array<double, kAxes> hint_slowed_;
  double hint_line_ = Profile::kNoHint;
  // Scratch for the per-axis profiles of one update (kept here, not on the stack).
  std::array<Profile, kAxes> fastest_;
  std::array<Profile, kAxes> slowed_;
  // The position plan being followed.
  struct Kept {
    bool valid = false;
    State start, next;
    Vec target = Vec::Zero();
    Vec direction = Vec::Zero();
    double dt = 0.0;
    double duration = 0.0;
    std::uint64_t cycles = 0;
    bool line = false;
    Sync sync = Sync::kPhase;
    std::array<const Profile*, kAxes> profiles{};
  } kept_;
  bool followed_ = false;
};

}  // namespace tactus::motion

#include "firmware/core/motion/trajectory_sync.h"  // IWYU pragma: keep (the definitions)
