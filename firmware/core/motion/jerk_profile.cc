#include "firmware/core/motion/jerk_profile.h"

#include <cmath>

#include "firmware/core/motion/monotone_root.h"

namespace tactus::motion {

bool Limits::Valid() const {
  return std::isfinite(velocity) && std::isfinite(acceleration) && std::isfinite(jerk) &&
         velocity > 0.0 && acceleration > 0.0 && jerk > 0.0;
}

State Integrate(const State& s, double jerk, double t) {
  return {s.position + t * (s.velocity + t * (s.acceleration / 2.0 + t * jerk / 6.0)),
          s.velocity + t * (s.acceleration + t * jerk / 2.0), s.acceleration + t * jerk};
}

namespace {

VelocityChange PlanVelocityChange(double v0, double a0, double v1, const Limits& limits) {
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
double Distance(const VelocityChange& c, double v0, double a0) {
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
Shape Stop(double vp, const Limits& limits) {
  const double a = limits.acceleration, j = limits.jerk, speed = std::fabs(vp);
  const double t = speed * j <= a * a ? 2.0 * std::sqrt(speed / j) : speed / a + a / j;
  return {0.5 * vp * t, t};
}
Shape ShapeOf(const State& start, const VelocityChange& up, double vp, const Limits& limits) {
  const Shape down = Stop(vp, limits);
  return {Distance(up, start.velocity, start.acceleration) + down.distance,
          up.Duration() + down.duration};
}
Shape Unpadded(const State& start, double vp, const Limits& limits) {
  return ShapeOf(start, PlanVelocityChange(start.velocity, start.acceleration, vp, limits), vp,
                 limits);
}

// The cruise velocity of the time-optimal rest-to-rest move over `distance` (>= 0), in
// closed form. Accelerating from rest to vp and braking back covers
//   D(vp) = vp (vp / a + a / j)        when vp >= a^2 / j (the acceleration limit is held)
//   D(vp) = 2 vp^(3/2) / sqrt(j)       below that,
// so vp = v_max when D(v_max) <= distance (the rest is cruise), else D(vp) = distance.
double RestToRestPeak(double distance, const Limits& limits) {
  const double a = limits.acceleration, j = limits.jerk, v = limits.velocity;
  const double corner = a * a / j;  // the vp from which the acceleration limit is reached
  const double d_max = v >= corner ? v * (v / a + a / j) : 2.0 * v * std::sqrt(v / j);
  if (d_max <= distance) return v;
  if (distance >= 2.0 * corner * a / j) {  // D(corner) = 2 a^3 / j^2
    const double b = a / j;
    return 0.5 * a * (-b + std::sqrt(b * b + 4.0 * distance / a));
  }
  return std::cbrt(0.25 * distance * distance * j);  // (D sqrt(j) / 2)^(2/3)
}

// A start braking (mirrored: moving forwards or not, a0 < 0) whose target lies between the
// two stops of the family below can reach it with one pulse: release the brake (jerk +j)
// for `release` s, then brake to rest (PlanVelocityChange to 0: harder, held at the
// acceleration limit if need be, then off). The acceleration never passes through zero on
// the way, so the velocity falls monotonically; the family of a velocity peak at a = 0
// needs two pulses there and is slower (the case: 14.31 ms against 18.24 ms).
Shape OnePulse(const State& s, double release, const Limits& limits) {
  const State r = Integrate(s, limits.jerk, release);
  const VelocityChange c = PlanVelocityChange(r.velocity, r.acceleration, 0.0, limits);
  return {r.position + Distance(c, r.velocity, r.acceleration), release + c.Duration()};
}

// The fastest vp of the two-pulse family where its displacement bulges over [0, v_s] (more
// than one root can lie there): every bracketed root is refined and the fastest kept.
template <typename F>
double TwoPulsePeak(F residual, const State& s, const Limits& limits, double v_s, double at_zero,
                    double at_vs, double rounding) {
  constexpr int kSamples = 8;
  double best_time = 1e300, vp = 0.0;
  double lo = 0.0, f_lo = at_zero;
  for (int k = 1; k <= kSamples; ++k) {
    const double hi = v_s * k / kSamples;
    const double f_hi = k == kSamples ? at_vs : residual(hi);
    if ((f_lo <= 0.0) != (f_hi <= 0.0)) {
      // A root in [lo, hi]: refine it with the function oriented upwards.
      const double sign = f_lo <= 0.0 ? 1.0 : -1.0;
      auto oriented = [&](double v) { return sign * residual(v); };
      const double root = IncreasingRoot(oriented, lo, hi, sign * f_lo, sign * f_hi, rounding);
      const double time = Unpadded(s, root, limits).duration;
      if (time < best_time) {
        best_time = time;
        vp = root;
      }
    }
    lo = hi;
    f_lo = f_hi;
  }
  return vp;
}

}  // namespace

void Profile::Push(double duration, double jerk, double end_acceleration) {
  if (!(duration > 0.0) || count_ >= kMaxSegments) return;
  segments_[static_cast<std::size_t>(count_++)] = {duration, jerk, end_acceleration, false, 0.0,
                                                   false,    0.0};
  duration_ += duration;
}

void Profile::PinVelocity(double velocity) {
  if (count_ == 0) return;
  Segment& last = segments_[static_cast<std::size_t>(count_ - 1)];
  last.pins_velocity = true;
  last.end_velocity = velocity;
}

void Profile::PinPosition(double position) {
  if (count_ == 0) return;
  Segment& last = segments_[static_cast<std::size_t>(count_ - 1)];
  last.pins_position = true;
  last.end_position = position;
}

void Profile::AppendVelocityChange(double v0, double a0, double v1, const Limits& limits) {
  AppendChange(PlanVelocityChange(v0, a0, v1, limits), v1);
}

void Profile::AppendChange(const VelocityChange& c, double v1) {
  const int before = count_;
  Push(c.t1, c.j1, c.a_peak);
  Push(c.t2, 0.0, c.a_peak);
  Push(c.t3, c.j3, 0.0);
  if (count_ > before) PinVelocity(v1);
}

Result<Profile> Profile::ToVelocity(const State& start, double velocity, const Limits& limits) {
  Profile p;
  p.start_ = start;
  if (!limits.Valid() || !std::isfinite(start.position) || !std::isfinite(start.velocity) ||
      !std::isfinite(start.acceleration) || !std::isfinite(velocity)) {
    return {Status::kInvalidArgument, p};
  }
  const double v1 = std::fmax(-limits.velocity, std::fmin(limits.velocity, velocity));
  p.AppendVelocityChange(start.velocity, start.acceleration, v1, limits);
  p.cruise_velocity_ = v1;
  return p;
}

namespace {

bool ValidInput(const State& start, double target, const Limits& limits) {
  return limits.Valid() && std::isfinite(start.position) && std::isfinite(start.velocity) &&
         std::isfinite(start.acceleration) && std::isfinite(target);
}

}  // namespace

Result<Profile> Profile::ToPosition(const State& start, double target, const Limits& limits,
                                    double hint) {
  Profile p;
  const Status status = PlanPosition(start, target, limits, hint, p);
  if (status != Status::kOk) return {status, p};
  return p;
}

Status Profile::PlanPosition(const State& start, double target, const Limits& limits, double hint,
                             Profile& p) {
  return Plan(start, target, limits, hint, true, p);
}

double Profile::StretchFrom(const State& start, double target, const Limits& limits,
                            const Profile& fastest, Profile& scratch) {
  if (!fastest.one_pulse_) return fastest.duration();
  if (Plan(start, target, limits, kNoHint, false, scratch) != Status::kOk) return 1e300;
  return scratch.duration();
}

Status Profile::Plan(const State& start, double target, const Limits& limits, double hint,
                     bool one_pulse, Profile& p) {
  // Velocity and acceleration below this fraction of their limits count as rest: the end
  // pins the target, so ignoring them moves nothing by more than ~1e-9 of a second's
  // travel at the limit.
  constexpr double kRest = 1e-9;
  p.start_ = start;
  p.count_ = 0;
  p.duration_ = 0.0;
  p.cruise_velocity_ = 0.0;
  p.one_pulse_ = false;
  if (!ValidInput(start, target, limits)) return Status::kInvalidArgument;
  // Work mirrored so that v_s, the velocity where the acceleration first reaches zero,
  // is not negative; mirror the jerks back at the end.
  const double j = limits.jerk;
  const double v_s_raw =
      start.velocity + start.acceleration * std::fabs(start.acceleration) / (2.0 * j);
  const double m = v_s_raw >= 0.0 ? 1.0 : -1.0;
  const State s{0.0, m * start.velocity, m * start.acceleration};
  const double distance = m * (target - start.position);
  const double vmax = limits.velocity;
  const double v_s = std::fmin(m * v_s_raw, vmax);
  auto residual = [&](double vp) { return Unpadded(s, vp, limits).distance - distance; };

  // Displacement rises with vp on [v_s, v_max] and on [-v_max, 0]; on [0, v_s] (slow down
  // to vp, then stop) it can bulge, with more than one root: every bracketed root there is
  // refined and the fastest profile kept.
  double vp = 0.0, cruise = 0.0;
  if (std::fabs(s.velocity) <= kRest * vmax &&
      std::fabs(s.acceleration) <= kRest * limits.acceleration) {
    // From rest: the closed form (the commonest plan, at every waypoint). A brake to rest
    // leaves rounding (1e-170 m/s seen); below kRest of the limits the state is at rest.
    const double sign = distance >= 0.0 ? 1.0 : -1.0;
    vp = sign * RestToRestPeak(std::fabs(distance), limits);
    if (std::fabs(vp) == vmax) cruise = std::fmax(0.0, -sign * residual(vp) / vmax);
    p.Build(PlanVelocityChange(s.velocity, s.acceleration, vp, limits), vp, cruise, m, target,
            limits);
    return Status::kOk;
  }
  const double hint_m = m * hint;
  const double at_vs = residual(v_s);
  const double at_zero = at_vs <= 0.0 ? 0.0 : residual(0.0);
  // A state already on a stop that ends on the target (the common re-plan of a stop) has
  // at_zero = 0 up to rounding: that stop is the answer.
  const double rounding =
      1e-13 *
      (std::fabs(distance) + std::fabs(s.velocity) * s.velocity / limits.acceleration + 1e-12);
  // The root of an increasing f on [lo, vmax] (f(lo) = flo <= 0), or vmax and the cruise
  // that makes up for f(vmax) <= 0. The hint narrows the bracket first; vmax is evaluated
  // only when the hint has not found the root (NaN: not yet).
  struct Solved {
    double w, cruise;
  };
  auto up_to_vmax = [&](auto f, double lo, double flo, double hint_w) {
    double hi = vmax, fhi = std::nan(""), w = 0.0;
    if (NarrowByHint(f, hint_w, 1e-9 * vmax, rounding, lo, hi, flo, fhi, w)) return Solved{w, 0.0};
    if (std::isnan(fhi)) fhi = f(vmax);
    if (fhi <= 0.0) return Solved{vmax, -fhi / vmax};  // hi is still vmax: cruise
    return Solved{IncreasingRoot(f, lo, hi, flo, fhi, rounding), 0.0};
  };
  if (at_vs <= 0.0) {  // the target is beyond stopping from v_s: go at least that fast
    const Solved r = up_to_vmax(residual, v_s, at_vs, hint_m);
    vp = r.w;
    cruise = r.cruise;
  } else if (std::fabs(at_zero) <= rounding) {
    vp = 0.0;
  } else if (at_zero > 0.0) {  // the target is short of the stopping point: come back
    // Mirrored in vp: -residual(-w) is increasing in w on [0, vmax].
    const Solved r = up_to_vmax([&](double w) { return -residual(-w); }, 0.0, -at_zero, -hint_m);
    vp = -r.w;
    cruise = r.cruise;
  } else if (one_pulse && s.acceleration < 0.0 && s.velocity <= vmax) {
    // The target lies between the stop that brakes harder at once (vp = 0) and the stop
    // from v_s: the fastest way there is one braking pulse (see OnePulse). Its distance
    // joins those two ends continuously as the release grows from 0 to -a0 / j.
    const double release_max = -s.acceleration / j;
    auto f = [&](double release) { return OnePulse(s, release, limits).distance - distance; };
    const double f_end = f(release_max);
    if (f_end >= 0.0) {
      const double release = IncreasingRoot(f, 0.0, release_max, at_zero, f_end, rounding);
      p.BuildOnePulse(s, release, m, target, limits);
      return Status::kOk;
    }
    vp = TwoPulsePeak(residual, s, limits, v_s, at_zero, at_vs, rounding);  // rounding at the end
  } else {
    vp = TwoPulsePeak(residual, s, limits, v_s, at_zero, at_vs, rounding);
  }
  p.Build(PlanVelocityChange(s.velocity, s.acceleration, vp, limits), vp, cruise, m, target,
          limits);
  return Status::kOk;
}

void Profile::Build(const VelocityChange& up, double vp, double cruise, double m, double target,
                    const Limits& limits) {
  AppendChange(up, vp);
  Push(cruise, 0.0, 0.0);
  AppendVelocityChange(vp, 0.0, 0.0, limits);
  Mirror(m);
  PinPosition(target);
  cruise_velocity_ = m * vp;
}

void Profile::BuildOnePulse(const State& s, double release, double m, double target,
                            const Limits& limits) {
  const State r = Integrate(s, limits.jerk, release);
  Push(release, limits.jerk, r.acceleration);
  AppendVelocityChange(r.velocity, r.acceleration, 0.0, limits);
  Mirror(m);
  PinPosition(target);
  one_pulse_ = true;
}

void Profile::Mirror(double m) {
  for (int i = 0; i < count_; ++i) {
    Segment& seg = segments_[static_cast<std::size_t>(i)];
    seg.jerk *= m;
    seg.end_acceleration *= m;
    seg.end_velocity *= m;
  }
}

Result<Profile> Profile::ToPositionIn(const State& start, double target, const Limits& limits,
                                      double duration, const Profile* known_fastest, double hint) {
  Profile fastest;
  if (known_fastest != nullptr) {
    fastest = *known_fastest;
  } else if (PlanPosition(start, target, limits, kNoHint, fastest) != Status::kOk) {
    return {Status::kInvalidArgument, fastest};
  }
  Profile p;
  const Status status = PlanPositionIn(start, target, limits, duration, fastest, hint, p);
  if (status != Status::kOk) return {status, fastest};
  return p;
}

Status Profile::PlanPositionIn(const State& start, double target, const Limits& limits,
                               double duration, const Profile& fastest, double hint, Profile& p) {
  if (!ValidInput(start, target, limits) || !std::isfinite(duration))
    return Status::kInvalidArgument;
  if (duration <= fastest.duration() * (1.0 + 1e-12)) {
    p = fastest;
    return Status::kOk;
  }
  double fastest_s = fastest.duration(), vp_opt = fastest.peak_velocity_target();
  if (fastest.one_pulse_) {
    // A one-pulse brake has no cruise to lengthen: the longer profiles are the two-pulse
    // family's, from its own fastest on (planned into `p`, which it is then stretched
    // from). The durations in between are blocked.
    if (Plan(start, target, limits, kNoHint, false, p) != Status::kOk ||
        duration < p.duration() * (1.0 - 1e-12))
      return Status::kInvalidArgument;
    if (duration <= p.duration() * (1.0 + 1e-12)) return Status::kOk;
    fastest_s = p.duration();
    vp_opt = p.peak_velocity_target();
  }
  const double distance = target - start.position;
  // Lower |vp| between the optimum and zero, cruising longer: total time grows from the
  // minimum towards infinity as vp -> 0 (when stopping now falls short of the target).
  if (vp_opt == 0.0) return Status::kInvalidArgument;
  auto excess = [&](double vp) {  // duration(vp) - duration, decreasing in |vp|
    const Shape s = Unpadded(start, vp, limits);
    return s.duration + (distance - s.distance) / vp - duration;
  };
  auto finish = [&](double vp) { return FinishIn(start, target, limits, duration, vp, p); };
  // In u = |vp| / |vp_opt| in (0, 1], -excess is increasing.
  auto g = [&](double u) { return -excess(u * vp_opt); };
  const double ghi = duration - fastest_s;  // g(1): the fastest profile
  // The previous cycle's cruise velocity, as a fraction of this cycle's fastest: when the
  // root is next to it (the re-plan of a synchronised move) the wide bracket below is
  // never needed.
  const double hint_u = hint / vp_opt;
  const double ftol = 1e-14 * duration;
  double u = 0.0, ulo = 0.0, uhi = 1.0, gulo = 0.0, guhi = ghi;
  if (ghi >= 0.0 && NarrowByHint(g, hint_u, 1e-9 * hint_u, ftol, ulo, uhi, gulo, guhi, u)) {
    return finish(u * vp_opt);
  }
  // Stopping now must fall short of the target, or no slower cruise reaches it.
  const double stop_gap = distance - Unpadded(start, 0.0, limits).distance;
  if (stop_gap * vp_opt <= 0.0) return Status::kInvalidArgument;
  // What is left of (0, 1] after the hint: its low end is found by going down in decades
  // unless the hint has given one.
  double lo = ulo, glo = gulo;
  if (!(lo > 0.0)) {
    lo = std::fmin(1e-9, 0.5 * uhi);
    glo = g(lo);
    while (glo > 0.0 && lo > 1e-300) {
      lo *= 1e-3;
      glo = g(lo);
    }
  }
  if (!(glo <= 0.0 && guhi >= 0.0)) return Status::kInvalidArgument;
  return finish(IncreasingRoot(g, lo, uhi, glo, guhi, ftol) * vp_opt);
}

Status Profile::FinishIn(const State& start, double target, const Limits& limits, double duration,
                         double vp, Profile& p) {
  const VelocityChange up = PlanVelocityChange(start.velocity, start.acceleration, vp, limits);
  const double cruise = (target - start.position - ShapeOf(start, up, vp, limits).distance) / vp;
  // Slowing to vp can carry the axis further than the target (it is already committed to
  // stopping there): the duration is blocked for this family, not something to clamp.
  if (!(cruise >= -1e-12 * duration)) return Status::kInvalidArgument;
  p.start_ = start;
  p.count_ = 0;
  p.duration_ = 0.0;
  p.one_pulse_ = false;
  p.AppendChange(up, vp);
  p.Push(std::fmax(0.0, cruise), 0.0, 0.0);
  p.AppendVelocityChange(vp, 0.0, 0.0, limits);
  p.PinPosition(target);
  p.cruise_velocity_ = vp;
  return Status::kOk;
}

}  // namespace tactus::motion
