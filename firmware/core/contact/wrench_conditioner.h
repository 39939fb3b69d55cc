// Turns raw sensor wrenches into contact wrenches: removes the tool's weight for the
// current orientation and the sensor's bias, low-pass filters, and flags saturation.
// Bias drifts (a Mini45's Fz zero moved 0.17 N in 10 min), so it is re-zeroed on
// command: the mean of (raw - weight) over a window with the tip free of contact.
// One-sample outliers (a spike, a corrupted frame that still decodes) are held back
// before anything else sees them.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/contact/tool_gravity.h"
#include "firmware/core/contact/wrench_noise.h"

namespace tactus::contact {

struct ConditionerConfig {
  ToolGravity gravity;                      // from calibration; its offsets are the initial bias
  Vec6 range = WrenchNoise::Mini45Range();  // raw, per axis
  double saturation_fraction = 0.98;        // |raw| >= fraction * range reads as saturated
  // First-order low-pass y += alpha (x - y); 1 passes samples through unfiltered.
  double lowpass_alpha = 1.0;
  // A sample whose force (or torque) differs from the last accepted sample by more than
  // this is held back for one sample: the output repeats, and the next sample is taken
  // whatever it is. A one-sample spike never reaches the filter, the bias window, the
  // detector or the explorer; a real step arrives one sample late. 0 turns a check off.
  double outlier_force_n = 0.0;
  double outlier_torque_nm = 0.0;

  Status Validate() const;
};

struct ConditionedWrench {
  Wrench wrench;                // contact wrench in the sensor frame
  Status status = Status::kOk;  // kSaturated, kNotFinite, or kBusy while re-zeroing
  bool held = false;            // an outlier held back: wrench repeats the last output
  // This sample's force minus the last accepted sample's (gravity removed, before the bias
  // and the filter), sensor frame, N; zero when held back or the first sample.
  Vec3 force_step = Vec3::Zero();
  // The contact force before the low-pass (weight and bias removed), sensor frame: for the
  // force guard, which must not wait for the filter's lag. Repeats while held back.
  Vec3 unfiltered_force = Vec3::Zero();
};

class WrenchConditioner {
 public:
  explicit WrenchConditioner(const ConditionerConfig& config);

  // One raw sample and the gravity vector in the sensor frame at that instant.
  ConditionedWrench Update(const Wrench& raw, const Vec3& gravity_in_sensor);

  // Averages the next `samples` contact-free samples into a new bias; Update reports
  // kBusy until done. samples must be at least 1.
  Status StartRezero(std::uint32_t samples);
  bool rezeroing() const { return rezero_remaining_ > 0; }
  const Wrench& bias() const { return bias_; }
  // Samples held back as outliers since construction.
  std::uint32_t outliers() const { return outliers_; }
  // The largest |force_step| of an accepted sample since construction, N: what the
  // outlier threshold must stay above.
  double largest_force_step_n() const { return largest_force_step_n_; }

 private:
  // Holds back `unloaded` (true) or takes it, setting `step` to its force step.
  bool IsOutlier(const Wrench& unloaded, Vec3& step);

  ConditionerConfig config_;
  Wrench bias_;
  Wrench filtered_;
  Vec3 unfiltered_force_ = Vec3::Zero();
  bool filter_primed_ = false;
  Wrench last_accepted_;
  double largest_force_step_n_ = 0.0;
  bool have_accepted_ = false;
  bool held_last_ = false;
  std::uint32_t outliers_ = 0;
  Vec6 rezero_sum_ = Vec6::Zero();
  std::uint32_t rezero_total_ = 0;
  std::uint32_t rezero_remaining_ = 0;
};

}  // namespace tactus::contact
