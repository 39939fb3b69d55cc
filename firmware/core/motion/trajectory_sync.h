// Time synchronisation for TrajectoryGenerator (trajectory_generator.h, which includes this
// at its end): every axis stretched to the slowest axis's minimum time, moved past the
// durations an axis cannot take (a one-pulse brake's, or those in which slowing down first
// carries it past its target: Profile::NextStretch).
#pragma once

#include "firmware/core/motion/trajectory_generator.h"

namespace tactus::motion {

template <int N>
double TrajectoryGenerator<N>::PastBlockedTimes(const State& current, const Vec& target,
                                                double slowest) {
  for (int pass = 0; pass < N; ++pass) {
    bool moved = false;
    for (int i = 0; i < N; ++i) {
      const Profile& fastest = fastest_[Idx(i)];
      if (!fastest.one_pulse() || fastest.duration() >= slowest - 1e-9) continue;
      const double from =
          Profile::StretchFrom(StateOf(current, i), target(i), Capped(i), fastest, slowed_[Idx(i)]);
      if (from > slowest && from < 1e300) {
        slowest = from;
        moved = true;
      }
    }
    if (!moved) break;
  }
  return slowest;
}

template <int N>
typename TrajectoryGenerator<N>::Step TrajectoryGenerator<N>::TimeSynced(const State& current,
                                                                         const Vec& target,
                                                                         double dt, double at_least,
                                                                         bool keep) {
  Step step;
  // Each cycle's roots start next to the previous cycle's (warm start).
  double slowest = at_least;
  bool any_one_pulse = false;
  for (int i = 0; i < N; ++i) {
    static_cast<void>(Profile::PlanPosition(StateOf(current, i), target(i), Capped(i),
                                            Extrapolated(i), fastest_[Idx(i)]));
    prev_vp_[Idx(i)] = hint_vp_[Idx(i)];
    hint_vp_[Idx(i)] = fastest_[Idx(i)].peak_velocity_target();
    slowest = std::fmax(slowest, fastest_[Idx(i)].duration());
    any_one_pulse = any_one_pulse || fastest_[Idx(i)].one_pulse();
  }
  if (any_one_pulse) slowest = PastBlockedTimes(current, target, slowest);
  step.sync = Sync::kTime;
  std::array<const Profile*, kAxes> profiles;
  // An axis that cannot take the common time (it lies in one of its blocked intervals)
  // moves it to where that interval ends, and every axis is stretched again; each axis
  // moves it at most once, and only later. kPartial only where no end is found.
  for (int pass = 0;; ++pass) {
    double next = slowest;
    bool blocked = false;
    for (int i = 0; i < N; ++i) {
      const Profile& fastest = fastest_[Idx(i)];
      profiles[Idx(i)] = &fastest;
      // Within a nanosecond of the slowest, or at its target and at rest (it waits): it is
      // synchronised already.
      if (fastest.duration() >= slowest - 1e-9 || fastest.duration() == 0.0) continue;
      if (Profile::PlanPositionIn(StateOf(current, i), target(i), Capped(i), slowest, fastest,
                                  hint_slowed_[Idx(i)], slowed_[Idx(i)]) == Status::kOk) {
        profiles[Idx(i)] = &slowed_[Idx(i)];
        hint_slowed_[Idx(i)] = slowed_[Idx(i)].peak_velocity_target();
      } else {
        blocked = true;
        next = std::fmax(next, Profile::NextStretch(StateOf(current, i), target(i), Capped(i),
                                                    fastest, slowest, slowed_[Idx(i)]));
      }
    }
    if (!blocked) break;
    if (pass >= N || !(next > slowest) || !(next < 1e300)) {
      step.sync = Sync::kPartial;
      break;
    }
    slowest = next;
  }
  Sample(profiles, dt, step);
  step.remaining_s = slowest;
  if (!keep) return Keep(step);
  StartKeeping(current, target, dt, false, Vec::Zero(), step.sync);
  kept_.profiles = profiles;
  kept_.duration = slowest;
  return Remember(Keep(step));
}

}  // namespace tactus::motion
