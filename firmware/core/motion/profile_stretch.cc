// The stretched one-axis profiles (jerk_profile.h): a prescribed duration longer than the
// minimum, for an axis that must finish with the others. The family is the minimum-time
// plan's with a lower cruise velocity |vp| and a longer cruise; where slowing to vp would
// carry the axis beyond its target, those durations are blocked (NextStretch finds where
// they end).
#include <array>
#include <cmath>

#include "firmware/core/motion/jerk_profile.h"
#include "firmware/core/motion/monotone_root.h"
#include "firmware/core/motion/profile_shapes.h"

namespace tactus::motion {

using shapes::PlanVelocityChange;
using shapes::Shape;
using shapes::ShapeOf;
using shapes::Unpadded;

namespace {

// Samples of (0, 1) in which the bulge is looked for (below).
constexpr int kBulgeSamples = 16;

// Lowering the cruise velocity vp = u vp_opt (u in (0, 1]) lengthens the profile while the
// velocity change to vp and the stop from it, with no cruise, stay short of the target. Where
// the start is fast and accelerating towards the target, that change can bulge past it for u
// in (lower, upper): the zero-cruise profiles there overshoot and the durations between
// theirs at `upper` and at `lower` are blocked. u = 0 for an end not found (no bulge).
struct Bulge {
  double lower = 0.0, lower_s = 0.0;  // the lowest u where it begins, and that profile's s
  double upper = 0.0, upper_s = 0.0;  // the highest u where it ends, and that profile's s
};

Bulge FindBulge(const State& start, double distance, const Limits& limits, double vp_opt) {
  const double sign = vp_opt > 0.0 ? 1.0 : -1.0;
  auto over = [&](double u) {  // > 0: the zero-cruise profile at u passes the target
    return sign * (Unpadded(start, u * vp_opt, limits).distance - distance);
  };
  const double rounding = 1e-13 * (std::fabs(distance) + 1e-12);
  std::array<double, kBulgeSamples + 1> f{};
  f[0] = over(0.0);
  f[kBulgeSamples] = over(1.0);
  for (int k = 1; k < kBulgeSamples; ++k)
    f[static_cast<std::size_t>(k)] = over(1.0 * k / kBulgeSamples);
  Bulge b;
  for (int k = 1; k <= kBulgeSamples; ++k) {
    const double flo = f[static_cast<std::size_t>(k - 1)], fhi = f[static_cast<std::size_t>(k)];
    if (flo <= 0.0 && fhi > 0.0) {
      b.lower = IncreasingRoot(over, 1.0 * (k - 1) / kBulgeSamples, 1.0 * k / kBulgeSamples, flo,
                               fhi, rounding);
      break;
    }
  }
  if (!(b.lower > 0.0)) return Bulge{};
  for (int k = kBulgeSamples; k >= 1; --k) {
    const double flo = f[static_cast<std::size_t>(k)], fhi = f[static_cast<std::size_t>(k - 1)];
    if (flo <= 0.0 && fhi > 0.0) {  // over(u) falls through zero: -over rises
      auto under = [&](double u) { return -over(u); };
      b.upper = IncreasingRoot(under, 1.0 * (k - 1) / kBulgeSamples, 1.0 * k / kBulgeSamples, -fhi,
                               -flo, rounding);
      break;
    }
  }
  b.lower_s = Unpadded(start, b.lower * vp_opt, limits).duration;
  if (b.upper > 0.0) b.upper_s = Unpadded(start, b.upper * vp_opt, limits).duration;
  return b;
}

}  // namespace

double Profile::NextStretch(const State& start, double target, const Limits& limits,
                            const Profile& fastest, double duration, Profile& scratch) {
  const double from = StretchFrom(start, target, limits, fastest, scratch);
  if (!(from < 1e300)) return 1e300;
  if (duration < from) return from;
  const double vp_opt = (fastest.one_pulse_ ? scratch : fastest).peak_velocity_target();
  const double distance = target - start.position;
  if (vp_opt == 0.0 || (distance - Unpadded(start, 0.0, limits).distance) * vp_opt <= 0.0)
    return 1e300;
  const Bulge b = FindBulge(start, distance, limits, vp_opt);
  if (!(b.lower > 0.0)) return 1e300;
  if (b.upper > 0.0 && duration <= b.upper_s) return duration;
  return std::fmax(duration, b.lower_s);
}

double Profile::StretchFrom(const State& start, double target, const Limits& limits,
                            const Profile& fastest, Profile& scratch) {
  if (!fastest.one_pulse_) return fastest.duration();
  if (Plan(start, target, limits, kNoHint, false, scratch) != Status::kOk) return 1e300;
  return scratch.duration();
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
  if (!shapes::ValidInput(start, target, limits) || !std::isfinite(duration))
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
  // Searched in w = 1 / u: the cruise's share of the duration grows as 1 / u, so there the
  // duration is nearly linear and the root search's secants land close (in u, from the
  // whole bracket, they crawl in from the steep end).
  auto h = [&](double w) { return -g(1.0 / w); };  // increasing in w
  if (glo <= 0.0 && guhi >= 0.0 &&
      finish(vp_opt / IncreasingRoot(h, 1.0 / uhi, 1.0 / lo, -guhi, -glo, ftol)) == Status::kOk)
    return Status::kOk;
  // No root on the whole bracket, or one whose cruise is negative: the zero-cruise profiles
  // bulge past the target for some vp (FindBulge). The durations up to the bulge's upper end
  // are found above it, those from its lower end below it, and those between are blocked.
  const Bulge b = FindBulge(start, distance, limits, vp_opt);
  if (!(b.lower > 0.0)) return Status::kInvalidArgument;
  if (b.upper > 0.0 && duration <= b.upper_s) {
    const double gb = duration - b.upper_s;  // g(upper) <= 0 <= g(1)
    return finish(IncreasingRoot(g, b.upper, 1.0, gb, ghi, ftol) * vp_opt);
  }
  if (duration < b.lower_s * (1.0 - 1e-12)) return Status::kInvalidArgument;
  if (!(lo < b.lower)) {  // the hint's low end lies above the bulge: from the decades again
    lo = std::fmin(1e-9, 0.5 * b.lower);
    glo = g(lo);
    while (glo > 0.0 && lo > 1e-300) {
      lo *= 1e-3;
      glo = g(lo);
    }
  }
  if (!(glo <= 0.0)) return Status::kInvalidArgument;
  const double ga = std::fmax(0.0, duration - b.lower_s);  // g(lower) >= 0
  return finish(IncreasingRoot(g, lo, b.lower, glo, ga, ftol) * vp_opt);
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
