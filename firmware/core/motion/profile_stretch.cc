// The stretched one-axis profiles (jerk_profile.h): a prescribed duration longer than the
// minimum, for an axis that must finish with the others. The family is the minimum-time
// plan's with a lower cruise velocity |vp| and a longer cruise; where slowing to vp would
// carry the axis beyond its target, those durations are blocked and refused.
#include <cmath>

#include "firmware/core/motion/jerk_profile.h"
#include "firmware/core/motion/monotone_root.h"
#include "firmware/core/motion/profile_shapes.h"

namespace tactus::motion {

using shapes::PlanVelocityChange;
using shapes::Shape;
using shapes::ShapeOf;
using shapes::Unpadded;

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
  if (!(glo <= 0.0 && guhi >= 0.0)) return Status::kInvalidArgument;
  // Searched in w = 1 / u: the cruise's share of the duration grows as 1 / u, so there the
  // duration is nearly linear and the root search's secants land close (in u, from the
  // whole bracket, they crawl in from the steep end).
  auto h = [&](double w) { return -g(1.0 / w); };  // increasing in w
  return finish(vp_opt / IncreasingRoot(h, 1.0 / uhi, 1.0 / lo, -guhi, -glo, ftol));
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
