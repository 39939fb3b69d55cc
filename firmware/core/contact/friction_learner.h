// The object's friction ratio, learned from full sliding fits made soon after a
// re-zeroing, for the known-ratio fit afterwards.
//
// The sliding fit gets the friction's size from the torque alone; the torque's drift
// since the last re-zeroing (Mini45: about 1.7 mN*m after 12 s) moves the line of action
// by drift / force, 2-3 mm at 1 N, which turns the normal by 15-25 degrees on a tight
// plane. Fits in the first seconds after a re-zeroing are not yet drifted; their mean
// friction ratio, over every plane, is then the known ratio (one material assumed).
#pragma once

#include <cmath>
#include <cstdint>

#include "firmware/core/contact/contact_estimate.h"

namespace tactus::contact {

struct FrictionLearnerConfig {
  double window_s = 2.0;            // fits this soon after a re-zeroing teach the ratio
  double min_normal_force_n = 0.8;  // and only at this force or more
  std::uint32_t min_samples = 200;  // known once this many fits have taught it
  std::uint32_t memory = 5000;      // a running mean over about this many fits
  double max_ratio = 1.0;

  bool Valid() const {
    return std::isfinite(window_s) && window_s >= 0.0 && std::isfinite(min_normal_force_n) &&
           min_normal_force_n >= 0.0 && min_samples > 0 && memory >= min_samples &&
           std::isfinite(max_ratio) && max_ratio > 0.0;
  }
};

class FrictionLearner {
 public:
  explicit FrictionLearner(const FrictionLearnerConfig& config = {}) : config_(config) {}

  void Rezeroed() { since_rezero_s_ = 0.0; }
  void Advance(double dt) { since_rezero_s_ += dt; }
  // True while fits still teach (the window after a re-zeroing, or not yet known).
  bool learning() const { return since_rezero_s_ <= config_.window_s || !known(); }
  bool known() const { return count_ >= config_.min_samples; }
  double ratio() const { return ratio_; }
  std::uint32_t samples() const { return count_; }
  double since_rezero_s() const { return since_rezero_s_; }

  // A sliding fit's result; taken when it is good, taught in the window, and strong enough.
  void Offer(const ContactEstimate& e) {
    if (since_rezero_s_ > config_.window_s || !e.ok() ||
        !(e.normal_force >= config_.min_normal_force_n) || !std::isfinite(e.friction_ratio) ||
        e.friction_ratio > config_.max_ratio) {
      return;
    }
    if (count_ < config_.memory) ++count_;
    ratio_ += (e.friction_ratio - ratio_) / static_cast<double>(count_);
  }

 private:
  FrictionLearnerConfig config_;
  double since_rezero_s_ = 1e9;  // no re-zeroing seen yet: nothing taught
  double ratio_ = 0.0;
  std::uint32_t count_ = 0;
};

}  // namespace tactus::contact
