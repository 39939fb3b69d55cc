// The shapes the one-axis profiles are built of (jerk_profile.h), shared by the minimum-time
// plan (jerk_profile.cc) and the stretched one (profile_stretch.cc). Internal to the motion
// directory; inline, so that the root searches that evaluate them thousands of times a
// second keep them inlined.
#pragma once

#include <cmath>

#include "firmware/core/motion/jerk_profile.h"

namespace tactus::motion::shapes {

inline VelocityChange PlanVelocityChange(double v0, double a0, double v1, const Limits& limits) {
  const double j = limits.jerk;
  // Bringing a to zero at once ends at v_stop; the target above it means accelerate.
  const double v_stop = v0 + a0 * std::fabs(a0) / (2.0 * j);
  const double dir = v1 >= v_stop ? 1.0 : -1.0;
  // In the direction's frame: a0' = dir a0, dv = dir (v1 - v0) >= -a0'|a0'|/(2j).
  const double a0d = dir * a0;
  const double dv = dir * (v1 - v0);
  const double unconstrained = std::sqrt(std::fmax(0.0, j * dv + a0d * a0d / 2.0));
  const double peak = std::fmin(unconstrained, limits.acceleration);
  VelocityChange c;
  c.t1 = std::fabs(peak - a0d) / j;
  c.j1 = dir * (peak >= a0d ? j : -j);
  const double dv1 = (a0d + peak) / 2.0 * c.t1;
  c.t3 = peak / j;
  c.j3 = -dir * j;
  const double dv3 = peak * c.t3 / 2.0;
  c.t2 = peak > 0.0 ? std::fmax(0.0, (dv - dv1 - dv3) / peak) : 0.0;
  c.a_peak = dir * peak;
  return c;
}

// Displacement of a velocity change, by exact integration of its segments.
inline double Distance(const VelocityChange& c, double v0, double a0) {
  State s{0.0, v0, a0};
  s = Integrate(s, c.j1, c.t1);
  s = Integrate(s, 0.0, c.t2);
  s = Integrate(s, c.j3, c.t3);
  return s.position;
}

// Displacement and duration of accelerate-to-vp then stop, without cruise.
struct Shape {
  double distance, duration;
};
// The stop from (vp, 0) to rest, PlanVelocityChange(vp, 0, 0) in closed form: its peak
// deceleration is min(sqrt(j |vp|), a), and its velocity is point-symmetric about its
// middle, so it covers vp T / 2.
inline Shape Stop(double vp, const Limits& limits) {
  const double a = limits.acceleration, j = limits.jerk, speed = std::fabs(vp);
  const double t = speed * j <= a * a ? 2.0 * std::sqrt(speed / j) : speed / a + a / j;
  return {0.5 * vp * t, t};
}
inline Shape ShapeOf(const State& start, const VelocityChange& up, double vp,
                     const Limits& limits) {
  const Shape down = Stop(vp, limits);
  return {Distance(up, start.velocity, start.acceleration) + down.distance,
          up.Duration() + down.duration};
}
inline Shape Unpadded(const State& start, double vp, const Limits& limits) {
  return ShapeOf(start, PlanVelocityChange(start.velocity, start.acceleration, vp, limits), vp,
                 limits);
}

inline bool ValidInput(const State& start, double target, const Limits& limits) {
  return limits.Valid() && std::isfinite(start.position) && std::isfinite(start.velocity) &&
         std::isfinite(start.acceleration) && std::isfinite(target);
}

}  // namespace tactus::motion::shapes

namespace tactus::motion {

// The segments a plan is built of (both files build plans).
inline void Profile::Push(double duration, double jerk, double end_acceleration) {
  if (!(duration > 0.0) || count_ >= kMaxSegments) return;
  segments_[static_cast<std::size_t>(count_++)] = {duration, jerk, end_acceleration, false, 0.0,
                                                   false,    0.0};
  duration_ += duration;
}

inline void Profile::PinVelocity(double velocity) {
  if (count_ == 0) return;
  Segment& last = segments_[static_cast<std::size_t>(count_ - 1)];
  last.pins_velocity = true;
  last.end_velocity = velocity;
}

inline void Profile::PinPosition(double position) {
  if (count_ == 0) return;
  Segment& last = segments_[static_cast<std::size_t>(count_ - 1)];
  last.pins_position = true;
  last.end_position = position;
}

inline void Profile::AppendVelocityChange(double v0, double a0, double v1, const Limits& limits) {
  AppendChange(shapes::PlanVelocityChange(v0, a0, v1, limits), v1);
}

inline void Profile::AppendChange(const VelocityChange& c, double v1) {
  const int before = count_;
  Push(c.t1, c.j1, c.a_peak);
  Push(c.t2, 0.0, c.a_peak);
  Push(c.t3, c.j3, 0.0);
  if (count_ > before) PinVelocity(v1);
}

}  // namespace tactus::motion
