#include "firmware/core/explore/back_off.h"

#include <cmath>

namespace tactus::explore {

Status BackOffConfig::Validate() const {
  const double values[] = {distance, floor_z, force_setpoint_n};
  for (double v : values) {
    if (!std::isfinite(v)) return Status::kNotFinite;
  }
  if (!(distance > 0.0) || !(force_setpoint_n > 0.0)) return Status::kInvalidArgument;
  return Status::kOk;
}

Status BackOff::Configure(const BackOffConfig& config) {
  const Status s = config.Validate();
  if (s == Status::kOk) config_ = config;
  return s;
}

void BackOff::Begin(const Vec3& commanded, const Vec3& away, const Vec3& pushing,
                    const Vec3& fallback, double force_n, bool repeat) {
  Vec3 dir = Vec3::UnitZ();
  if (away.norm() >= kTrustForceN) {
    dir = away.normalized();
  } else if (fallback.norm() > 1e-9) {
    dir = fallback.normalized();
  }
  if (!repeat) repeats_ = 0;
  force_ = force_n;
  if (pushing.norm() > 1e-9 && dir.dot(pushing) > 0.0) dir = -pushing.normalized();
  // Never into the table: a shaft contact low on the object can push the probe down, and
  // backing off along it drove the tip into the table (a 28 N trip in the property runs).
  // The tip's lowest point stays a millimetre above the table.
  if (commanded.z() + config_.distance * dir.z() < config_.floor_z) {
    dir.z() = std::fmin(1.0, (config_.floor_z - commanded.z()) / config_.distance);
    const double horizontal = std::sqrt(std::fmax(0.0, 1.0 - dir.z() * dir.z()));
    const double h = std::hypot(dir.x(), dir.y());
    if (h > 1e-9) {
      dir.x() *= horizontal / h;
      dir.y() *= horizontal / h;
    } else {
      dir = Vec3::UnitZ();
    }
  }
  s_ = 0.0;
  target_ = commanded + config_.distance * dir;
}

BackOff::Progress BackOff::Update(const Vec3& commanded, bool at_rest, bool in_contact,
                                  double force_n, double dt) {
  // Backing off into something (between a mug's handle and its wall, or a direction from a
  // faint reading): the force grows well past where it began.
  if (in_contact &&
      force_n > std::fmax(2.0 * config_.force_setpoint_n, force_ + config_.force_setpoint_n))
    return Progress::kWedged;
  s_ += dt;
  if (s_ > kTimeoutS) return Progress::kWedged;
  if ((commanded - target_).norm() >= 1e-6 || !at_rest) return Progress::kMoving;
  // Still touching: what follows (a re-zero, a search) needs the tip free.
  if (in_contact && force_n >= kTrustForceN)
    return ++repeats_ > kMaxRepeats ? Progress::kWedged : Progress::kStillTouching;
  return Progress::kClear;
}

}  // namespace tactus::explore
