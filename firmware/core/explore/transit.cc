#include "firmware/core/explore/transit.h"

#include <cmath>

#include "firmware/core/explore/back_off.h"

namespace tactus::explore {

Status TransitConfig::Validate() const {
  if (!std::isfinite(force_setpoint_n)) return Status::kNotFinite;
  return force_setpoint_n > 0.0 ? Status::kOk : Status::kInvalidArgument;
}

Status Transit::Configure(const TransitConfig& config) {
  const Status s = config.Validate();
  if (s == Status::kOk) config_ = config;
  return s;
}

void Transit::Add(const Vec3& p, bool capped, const Vec3& tilt) {
  if (count_ >= kMaxWaypoints) return;
  capped_[static_cast<std::size_t>(count_)] = capped;
  points_[static_cast<std::size_t>(count_)] = p;
  tilts_[static_cast<std::size_t>(count_)] = tilt;
  ++count_;
}

void Transit::Begin(bool arrive_free) {
  index_ = 0;
  arrive_free_ = arrive_free;
  armed_ = false;
  from_rest_ = false;
}

Transit::Progress Transit::Update(const Vec3& commanded, const Vec3& commanded_tilt, bool at_rest,
                                  bool in_contact, double force_n) {
  if (!in_contact) armed_ = true;
  // A contact where none is expected; or, while still leaving a contact, a force that grows.
  if (in_contact && (armed_ || force_n > 2.0 * config_.force_setpoint_n)) return Progress::kHit;
  // A transit starts from rest: following ends at 35 mm/s, and a position plan from rest is
  // closed-form, where one from a moving state costs the generator up to ~70k instructions
  // on the M7 in one cycle (docs/target.md). The brake takes about 50 ms.
  if (!from_rest_) {
    if (!at_rest) return Progress::kBraking;
    from_rest_ = true;
  }
  if (count_ == 0) return Progress::kArrived;
  // Arrived at rest (a position plan ends pinned at v = a = 0), so the next waypoint's plan
  // starts from rest too.
  if ((commanded - Target()).norm() > 1e-6 || (commanded_tilt - TargetTilt()).norm() > 1e-6 ||
      !at_rest)
    return Progress::kMoving;
  // Arrived still touching where a re-zero comes next (a transit that began in contact as a
  // plane closed and dragged the tip along the surface down to the next plane, 1.5 N growing
  // to 2.5 N, none of it a new contact): re-zeroing there took 2.5 N into the bias, and a
  // back-off then pressed 6.7 N while it read 4.0 N (built-in property run 4527).
  if (index_ + 1 >= count_ && arrive_free_ && (in_contact || force_n >= BackOff::kTrustForceN))
    return Progress::kArrivedTouching;
  return ++index_ < count_ ? Progress::kMoving : Progress::kArrived;
}

}  // namespace tactus::explore
