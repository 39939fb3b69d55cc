#include "firmware/core/contact/wrench_conditioner.h"

namespace tactus::contact {

Status ConditionerConfig::Validate() const {
  if (!std::isfinite(gravity.mass) || !gravity.mass_moment.allFinite() ||
      !gravity.force_offset.allFinite() || !gravity.torque_offset.allFinite() ||
      !range.allFinite() || !std::isfinite(saturation_fraction) || !std::isfinite(lowpass_alpha)) {
    return Status::kNotFinite;
  }
  if (gravity.mass < 0.0 || range.minCoeff() <= 0.0 || saturation_fraction <= 0.0 ||
      saturation_fraction > 1.0 || lowpass_alpha <= 0.0 || lowpass_alpha > 1.0) {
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
