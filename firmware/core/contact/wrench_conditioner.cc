#include "firmware/core/contact/wrench_conditioner.h"

namespace tactus::contact {

Status ConditionerConfig::Validate() const {
  if (!std::isfinite(gravity.mass) || !gravity.mass_moment.allFinite() ||
      !gravity.force_offset.allFinite() || !gravity.torque_offset.allFinite() ||
      !range.allFinite() || !std::isfinite(saturation_fraction) || !std::isfinite(lowpass_alpha) ||
      !std::isfinite(outlier_force_n) || !std::isfinite(outlier_torque_nm)) {
    return Status::kNotFinite;
  }
  if (gravity.mass < 0.0 || range.minCoeff() <= 0.0 || saturation_fraction <= 0.0 ||
      saturation_fraction > 1.0 || lowpass_alpha <= 0.0 || lowpass_alpha > 1.0 ||
      outlier_force_n < 0.0 || outlier_torque_nm < 0.0) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

WrenchConditioner::WrenchConditioner(const ConditionerConfig& config)
    : config_(config), bias_(config.gravity.Offsets()) {}

Status WrenchConditioner::StartRezero(std::uint32_t samples) {
  if (samples == 0) return Status::kInvalidArgument;
  rezero_sum_.setZero();
  rezero_total_ = samples;
  rezero_remaining_ = samples;
  return Status::kOk;
}

bool WrenchConditioner::IsOutlier(const Wrench& unloaded, Vec3& step) {
  // Never two in a row: the sample after a held one is taken, so a real step is late by
  // one sample and the check cannot hold the output for longer.
  bool outlier = false;
  double step_n = 0.0;
  step.setZero();
  if (have_accepted_) {
    const Wrench change = unloaded - last_accepted_;
    step = change.force;
    step_n = step.norm();
    outlier =
        !held_last_ &&
        ((config_.outlier_force_n > 0.0 && step_n > config_.outlier_force_n) ||
         (config_.outlier_torque_nm > 0.0 && change.torque.norm() > config_.outlier_torque_nm));
  }
  held_last_ = outlier;
  if (outlier) {
    ++outliers_;
    step.setZero();
  } else {
    last_accepted_ = unloaded;
    have_accepted_ = true;
    largest_force_step_n_ = std::fmax(largest_force_step_n_, step_n);
  }
  return outlier;
}

ConditionedWrench WrenchConditioner::Update(const Wrench& raw, const Vec3& gravity_in_sensor) {
  ConditionedWrench out;
  if (!AllFinite(raw) || !gravity_in_sensor.allFinite()) {
    out.status = Status::kNotFinite;
    return out;  // the filter keeps its state: one bad sample does not poison it
  }
  const Vec6 raw_vector = raw.AsVector();
  const bool saturated =
      (raw_vector.cwiseAbs() - config_.saturation_fraction * config_.range).maxCoeff() >= 0.0;
  const Wrench unloaded = raw - config_.gravity.Weight(gravity_in_sensor);
  if (IsOutlier(unloaded, out.force_step)) {
    // Held back: the bias window does not count it, the filter does not see it. Without
    // a primed filter there is no output to repeat, and the sample reads as busy.
    out.held = true;
    out.wrench = filtered_;
    out.unfiltered_force = unfiltered_force_;
    out.status = saturated                                  ? Status::kSaturated
                 : rezero_remaining_ > 0 || !filter_primed_ ? Status::kBusy
                                                            : Status::kOk;
    return out;
  }

  if (rezero_remaining_ > 0) {
    if (saturated) {  // a saturated window cannot give a bias: start the window again
      rezero_sum_.setZero();
      rezero_remaining_ = rezero_total_;
    } else {
      rezero_sum_ += unloaded.AsVector();
      if (--rezero_remaining_ == 0) {
        bias_ = Wrench::FromVector(rezero_sum_ / static_cast<double>(rezero_total_));
        filter_primed_ = false;
      }
    }
    out.status = saturated ? Status::kSaturated : Status::kBusy;
    return out;
  }

  const Wrench contact = unloaded - bias_;
  unfiltered_force_ = contact.force;
  out.unfiltered_force = unfiltered_force_;
  if (!filter_primed_) {
    filtered_ = contact;
    filter_primed_ = true;
  } else {
    filtered_ = filtered_ + (contact - filtered_) * config_.lowpass_alpha;
  }
  out.wrench = filtered_;
  out.status = saturated ? Status::kSaturated : Status::kOk;
  return out;
}

}  // namespace tactus::contact
