#include "firmware/core/safety/force_guard.h"

#include <cmath>

namespace tactus::safety {
namespace {

constexpr double kUnlimited = 1e9;  // m/s: no cap from a constraint that does not apply

}  // namespace

Status ForceGuardConfig::Validate() const {
  for (double v : {stop_force_n, max_stiffness_n_per_m, stiffness_margin, latency_s, deceleration,
                   jerk, direction_force_n, turn_deceleration, turn_jerk, shaft_length, floor_z,
                   envelope_radius, envelope_top, tip_radius}) {
    if (!std::isfinite(v)) return Status::kNotFinite;
  }
  if (!envelope_centre.allFinite()) return Status::kNotFinite;
  if (envelope_radius < 0.0 || tip_radius < 0.0) return Status::kInvalidArgument;
  if (!(stop_force_n > 0.0) || !(max_stiffness_n_per_m > 0.0) || !(stiffness_margin >= 1.0) ||
      !(latency_s >= 0.0) || !(deceleration > 0.0) || !(jerk > 0.0) || !(direction_force_n > 0.0) ||
      !(turn_deceleration > 0.0) || !(turn_jerk > 0.0) || !(shaft_length > 0.0))
    return Status::kInvalidArgument;
  return Status::kOk;
}

Status ForceGuard::Configure(const ForceGuardConfig& config) {
  const Status s = config.Validate();
  if (s == Status::kOk) config_ = config;
  return s;
}

namespace {

// The brake from v at zero acceleration: jerk to -A over A/J, hold, jerk back; it travels
// v^2 / (2A) + v A / (2J) (at most that when v < A^2 / J and the brake never reaches A).
// A motion still reaching its speed (accelerating, the acceleration ramping down at J to
// reach it, within A / J) gets there inside the latency when A / J <= L; otherwise the brake
// starts up to A / J - L later. The same for the tip (m) and the tool's turn (rad).
struct Brake {
  double latency, a, j;
  double Delay() const { return latency + std::fmax(0.0, a / j - latency); }
  double Travel(double speed) const {
    const double v = std::fmax(0.0, speed);
    return Delay() * v + v * v / (2.0 * a) + v * a / (2.0 * j);
  }
  // The largest speed whose stop travels at most `distance`.
  double Speed(double distance) const {
    if (!(distance > 0.0)) return 0.0;
    const double quad = 1.0 / (2.0 * a);
    const double lin = Delay() + a / (2.0 * j);
    return (-lin + std::sqrt(lin * lin + 4.0 * quad * distance)) / (2.0 * quad);
  }
};

Brake TipBrake(const ForceGuardConfig& c) { return {c.latency_s, c.deceleration, c.jerk}; }
Brake TurnBrake(const ForceGuardConfig& c) {
  return {c.latency_s, c.turn_deceleration, c.turn_jerk};
}

}  // namespace

double ForceGuard::TurnStopAngle(double rate) const { return TurnBrake(config_).Travel(rate); }

double ForceGuard::StopDistance(double speed) const { return TipBrake(config_).Travel(speed); }

double ForceGuard::StopSpeed(double distance) const { return TipBrake(config_).Speed(distance); }

double ForceGuard::PlanningStiffness(double stiffest_measured, bool tip_and_shaft) const {
  const double one =
      stiffest_measured > 0.0
          ? std::fmin(config_.max_stiffness_n_per_m, config_.stiffness_margin * stiffest_measured)
          : config_.max_stiffness_n_per_m;
  return tip_and_shaft ? kTipAndShaft * one : one;
}

// The force a new contact may add while the tip moves along `rest` (the part of its motion
// that does not back out of the present contact), so that the sum stays within stop_force_n,
// whatever the new surface's orientation. With the present force F_c along u, rest at an
// angle alpha from -u, and X the new force a head-on contact would reach, the worst sum over
// the new surface's normal m (its force scales with the approach speed, at most linearly:
// the stop distance is convex) is
//   |F|^2 <= F_c^2 + X^2/2 + F_c X cos(alpha) + sqrt(X^4/4 + F_c^2 X^2 + F_c X^3 cos(alpha)),
// and that is at most F_s^2 exactly when
//   X^2 (F_c^2 sin^2(alpha) + R) + 2 R F_c cos(alpha) X - R^2 <= 0,   R = F_s^2 - F_c^2:
// F_s - F_c straight in (alpha = 0), R / F_s along the surface (alpha = 90 degrees).
double ForceGuard::Budget(const Vec3& rest, const Vec3& force) const {
  const double fs = config_.stop_force_n, fc = force.norm();
  const double r = fs * fs - fc * fc;
  if (!(r > 0.0)) return 0.0;
  double cos_a = 1.0;  // a faint force has no direction: as if straight in
  const double n = rest.norm();
  if (fc >= config_.direction_force_n && n > 0.0)
    cos_a = std::fmax(0.0, -rest.dot(force) / (n * fc));
  const double sin2 = std::fmax(0.0, 1.0 - cos_a * cos_a);
  const double a = fc * fc * sin2 + r, b = 2.0 * r * fc * cos_a;
  return (-b + std::sqrt(b * b + 4.0 * a * r * r)) / (2.0 * a);
}

// The part of v that does not back out of the present contact (along its force). A motion
// within 45 degrees of the force backs out faster than it can press into anything new (the
// present force falls at k times its away part, a new one rises at most at k times the rest),
// so all of it counts as backing out: a back-off that does not leave exactly along the force
// still leaves a contact held above the stop force (a shaft and a tip on a bottle at 4.4 N
// held a back-off still in the property runs).
Vec3 ForceGuard::Rest(const Vec3& v, const Vec3& force) const {
  const double fc = force.norm();
  if (fc < config_.direction_force_n) return v;
  const Vec3 u = force / fc;
  const double away = std::fmax(0.0, v.dot(u));
  const Vec3 rest = v - away * u;
  return away >= rest.norm() && away > 0.0 ? Vec3(Vec3::Zero()) : rest;
}

double ForceGuard::RestSpeed(const Vec3& rest, const Vec3& force, double stiffness) const {
  return StopSpeed(Budget(rest, force) / stiffness);
}

// Backing out, the present contact is assumed to fall as a new one rises; a shaft that drags
// along an edge, or a tip wedged under a rim, does not let it fall (an escape from a mug's
// handle held 1.4 N while it backed 5 mm out along the force, met the rim and peaked at 5.0 N
// against the stop force's 4 N in the generated property runs). So the present force counts
// against the new one here too, down to a share of the stop force that lets a back-off from
// above the stop force still move.
double ForceGuard::AwaySpeed(const Vec3& force, double stiffness) const {
  constexpr double kLeastAwayShare = 0.5;
  const double budget =
      std::fmax(config_.stop_force_n - force.norm(), kLeastAwayShare * config_.stop_force_n);
  return StopSpeed(budget / stiffness);
}

double ForceGuard::DownSpeed(double z) const { return StopSpeed(z - config_.floor_z); }

// A point is the segment from it to itself.
double ForceGuard::Clearance(const Vec3& p) const { return ToolClearance(p, p); }

// The clearance is a convex function of p (the larger of two distances to convex sets), so a
// straight stop of length s along d keeps at least c + s grad(c).d of it: a motion whose stop
// cannot use up the clearance meets nothing.
double ForceGuard::FreeSpeed(const Vec3& p, const Vec3& direction) const {
  const double c = Clearance(p);
  const double n = direction.norm();
  if (!(c > 0.0) || !(n > 0.0)) return 0.0;
  const Eigen::Vector2d radial = p.head<2>() - config_.envelope_centre;
  const double out = radial.norm() - config_.envelope_radius;
  const double above = p.z() - config_.envelope_top;
  Vec3 gradient = Vec3::UnitZ();
  if (out >= above)
    gradient = radial.norm() > 0.0 ? Vec3(radial.x(), radial.y(), 0.0) / radial.norm()
                                   : Vec3(Vec3::Zero());
  const double closing = -gradient.dot(direction) / n;
  if (closing <= 1e-9) return kUnlimited;
  return StopSpeed(c / closing);
}

Vec3 ForceGuard::LimitVelocity(const Vec3& target, const Vec3& force, const Vec3& tip,
                               double stiffness) const {
  Vec3 v = LimitForForce(target, force, tip, stiffness);
  v.z() = std::fmax(v.z(), -DownSpeed(tip.z()));
  return v;
}

Vec3 ForceGuard::LimitForForce(const Vec3& target, const Vec3& force, const Vec3& tip,
                               double stiffness) const {
  const double free = FreeSpeed(tip, target);
  Vec3 rest = Rest(target, force);
  const Vec3 away = target - rest;
  const bool along = rest.norm() > 1e-9;
  const double allowed = std::fmax(free, RestSpeed(rest, force, stiffness));
  if (rest.norm() > allowed) rest *= allowed / rest.norm();
  Vec3 v = rest + away;
  // The whole motion: what backing out may meet, and no less than what the part along the
  // surface may keep.
  const double total =
      std::fmax(std::fmax(free, AwaySpeed(force, stiffness)), along ? allowed : 0.0);
  if (v.norm() > total) v *= total / v.norm();
  return v;
}

double ForceGuard::LineSpeedCap(const Vec3& direction, const Vec3& force, const Vec3& tip,
                                double stiffness) const {
  const double n = direction.norm();
  if (!(n > 0.0)) return 0.0;
  const Vec3 d = direction / n;
  const Vec3 rest = Rest(d, force);
  const double free = FreeSpeed(tip, d);
  double cap = std::fmax(free, AwaySpeed(force, stiffness));
  if (rest.norm() > 1e-9) {
    const double allowed = std::fmax(free, RestSpeed(rest, force, stiffness));
    cap = std::fmin(std::fmax(cap, allowed), allowed / rest.norm());
  }
  return std::fmin(cap, kUnlimited);
}

bool ForceGuard::Stoppable(const Vec3& velocity, const Vec3& force, const Vec3& tip,
                           double stiffness) const {
  const Vec3 limited = LimitForForce(velocity, force, tip, stiffness);
  return (limited - velocity).norm() <= 1e-9 + 1e-6 * velocity.norm();
}

// As StopSpeed, in angle, with the turn's brake: the largest rate whose stop turns the tool by
// at most the angle a contact at the shaft's end may take (or its clearance allows).
double ForceGuard::TurnRateCap(const Vec3& force, double stiffness, double clearance) const {
  const double budget = std::fmax(0.0, config_.stop_force_n - force.norm());
  const double lever = config_.shaft_length;
  const double angle = std::fmax(budget / stiffness, std::fmax(0.0, clearance)) / lever;
  return TurnBrake(config_).Speed(angle);
}

// Every point of the segment is at least as far above the envelope's top as its lower end,
// and at least as far from its axis as the segment's nearest point (in the horizontal plane):
// each of the clearance's two parts bounds it from below on the whole segment.
double ForceGuard::ToolClearance(const Vec3& tip, const Vec3& sensor) const {
  if (!(config_.envelope_radius > 0.0)) return 0.0;
  const double above = std::fmin(tip.z(), sensor.z()) - config_.envelope_top;
  const Eigen::Vector2d a = tip.head<2>() - config_.envelope_centre;
  const Eigen::Vector2d d = sensor.head<2>() - tip.head<2>();
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::fmin(1.0, std::fmax(0.0, -a.dot(d) / dd)) : 0.0;
  const double out = (a + t * d).norm() - config_.envelope_radius;
  return std::fmax(out, above) - config_.tip_radius;
}

Vec3 ForceGuard::ClampTarget(const Vec3& target) const {
  return {target.x(), target.y(), std::fmax(target.z(), config_.floor_z)};
}

}  // namespace tactus::safety
