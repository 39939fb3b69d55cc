#include "firmware/core/contact/contact_detector.h"

#include <cmath>

namespace tactus::contact {

ContactDetectorConfig ContactDetectorConfig::FromNoise(double force_magnitude_sigma_n) {
  ContactDetectorConfig config;
  config.on_threshold_n = 5.0 * force_magnitude_sigma_n;
  config.off_threshold_n = 2.5 * force_magnitude_sigma_n;
  return config;
}

Status ContactDetectorConfig::Validate() const {
  if (!std::isfinite(on_threshold_n) || !std::isfinite(off_threshold_n)) return Status::kNotFinite;
  if (!(off_threshold_n > 0.0) || !(on_threshold_n > off_threshold_n) || debounce_on == 0 ||
      debounce_off == 0) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

bool ContactDetector::Update(double force_magnitude_n) {
  // A NaN reading counts as "no evidence of contact" for entering and as "lost" for
  // leaving: the supervisor deals with the bad sample itself.
  const bool beyond = in_contact_ ? !(force_magnitude_n >= config_.off_threshold_n)
                                  : (force_magnitude_n > config_.on_threshold_n);
  if (!beyond) {
    count_ = 0;
    return in_contact_;
  }
  const std::uint16_t needed = in_contact_ ? config_.debounce_off : config_.debounce_on;
  if (++count_ >= needed) {
    in_contact_ = !in_contact_;
    count_ = 0;
  }
  return in_contact_;
}

}  // namespace tactus::contact
