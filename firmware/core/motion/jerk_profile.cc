#include "firmware/core/motion/jerk_profile.h"

#include <cmath>

#include "firmware/core/motion/monotone_root.h"
#include "firmware/core/motion/profile_shapes.h"

namespace tactus::motion {

bool Limits::Valid() const {
  return std::isfinite(velocity) && std::isfinite(acceleration) && std::isfinite(jerk) &&
         velocity > 0.0 && acceleration > 0.0 && jerk > 0.0;
}

namespace {

using shapes::Distance;
using shapes::PlanVelocityChange;
using shapes::Shape;
using shapes::Unpadded;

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
  if (!shapes::ValidInput(start, target, limits)) return Status::kInvalidArgument;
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

}  // namespace tactus::motion
