// Contact / no-contact from the conditioned force magnitude, with hysteresis and
// debounce so noise near the threshold does not chatter.
#pragma once

#include <cstdint>

#include "common/status.h"

namespace tactus::contact {

struct ContactDetectorConfig {
  double on_threshold_n = 0.3;    // contact after debounce_on samples above this
  double off_threshold_n = 0.15;  // contact lost after debounce_off samples below this
  std::uint16_t debounce_on = 3;
  std::uint16_t debounce_off = 5;

  // Thresholds from the noise of |F| when nothing touches (see WrenchNoise): on at
  // 5 sigma, off at 2.5 sigma (a Mini45 threshold of 0.11 N was ~5 sigma of its
  // 0.1 s averaged scatter).
  static ContactDetectorConfig FromNoise(double force_magnitude_sigma_n);
  Status Validate() const;
};

class ContactDetector {
 public:
  explicit ContactDetector(const ContactDetectorConfig& config) : config_(config) {}

  // Returns whether the tip is in contact after this sample.
  bool Update(double force_magnitude_n);
  bool in_contact() const { return in_contact_; }
  void Reset() {
    in_contact_ = false;
    count_ = 0;
  }
  const ContactDetectorConfig& config() const { return config_; }

 private:
  ContactDetectorConfig config_;
  bool in_contact_ = false;
  std::uint16_t count_ = 0;
};

}  // namespace tactus::contact
