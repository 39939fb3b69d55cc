#include "firmware/core/explore/press.h"

#include <cmath>

namespace tactus::explore {

Status PressConfig::Validate() const {
  const double values[] = {speed, force_setpoint_n, max_travel, filter_time_constant_s,
                           top_face_normal_z};
  for (double v : values) {
    if (!std::isfinite(v)) return Status::kNotFinite;
  }
  if (!(speed > 0.0) || !(force_setpoint_n > 0.0) || !(max_travel > 0.0) ||
      filter_time_constant_s < 0.0 || !(top_face_normal_z > 0.0))
    return Status::kInvalidArgument;
  return Status::kOk;
}

Status Press::Configure(const PressConfig& config) {
  const Status s = config.Validate();
  if (s == Status::kOk) config_ = config;
  return s;
}

void Press::Begin(const Vec3& direction, const Vec3& from, const Vec3& limit_from,
                  double limit_travel, bool face_rule) {
  direction_ = direction.normalized();
  from_ = from;
  limit_from_ = limit_from;
  limit_travel_ = limit_travel;
  face_rule_ = face_rule;
  fit_.Reset();
  s_ = 0.0;
  lost_cycles_ = 0;
  top_face_cycles_ = 0;
  travel_filtered_ = 0.0;
  travel_primed_ = false;
  along_sum_ = 0.0;
  measured_ = 0.0;
  rise_ = 0.0;
}

Press::Progress Press::Update(const ExplorerInputs& in) {
  if (!in.in_contact) return ++lost_cycles_ < kLostCycles ? Progress::kPressing : Progress::kLost;
  lost_cycles_ = 0;
  s_ += in.dt;
  if (s_ > kHeldTravelTimes * config_.max_travel / config_.speed) return Progress::kHeld;
  const bool solved = in.contact_status == Status::kOk;
  const double fn = solved ? in.normal_force : in.force.norm();
  if (solved) {
    // Travel into the surface along its normal, against the normal force.
    const double along = in.tip_normal.dot(direction_);
    // The force comes through the conditioner's low-pass: lag the travel by the same
    // filter, or the fit reads the lag as softness.
    const double travel = (in.tip - from_).dot(direction_);
    if (fit_.count() == 0 && !travel_primed_) {
      travel_filtered_ = travel;
      travel_primed_ = true;
    }
    const double tau = config_.filter_time_constant_s;
    travel_filtered_ +=
        (tau > 0.0 ? 1.0 - std::exp(-in.dt / tau) : 1.0) * (travel - travel_filtered_);
    if (along > kFitLeastAlong && fn > kFitLeastForceN &&
        fn < kFitMostSetpointShare * config_.force_setpoint_n) {
      fit_.Add(travel_filtered_, fn);
      along_sum_ += along;
    }
  }
  top_face_cycles_ = face_rule_ && solved && std::abs(in.tip_normal.z()) > config_.top_face_normal_z
                         ? top_face_cycles_ + 1
                         : 0;
  if (top_face_cycles_ >= kTopFaceCycles) return Progress::kTopFace;
  if (fn >= config_.force_setpoint_n) {
    // Force against travel along the press is k times the cosine between the press and the
    // normal.
    const double slope = fit_.Stiffness(0.0);
    const double mean_along = fit_.count() > 0 ? along_sum_ / fit_.count() : 0.0;
    measured_ = slope > 0.0 && mean_along > 0.0 ? slope / mean_along : 0.0;
    const double rise = measured_ > 0.0 ? 0.0 : fit_.Stiffness(0.0, kRiseLeastSamples);
    rise_ = rise > 0.0 && mean_along > 0.0 ? rise / mean_along : 0.0;
    return Progress::kReached;
  }
  if ((in.tip - limit_from_).dot(direction_) > limit_travel_) return Progress::kOvershot;
  return Progress::kPressing;
}

}  // namespace tactus::explore
