#include "firmware/core/controller_config.h"

#include <cmath>

namespace tactus {
namespace {
// Tilts past this (rad, 80 degrees) are not offered: the shaft would lie along the table.
constexpr double kMaxTiltRad = 1.3962634015954636;
}  // namespace

ControllerConfig::ControllerConfig() {
  // First-order low-pass with a 10 ms time constant at 1 kHz: the Mini45's one-sample
  // noise falls to about a quarter (sqrt(alpha / (2 - alpha))), while a 35 mm/s slide
  // turns the normal by under 0.01 rad in that time.
  conditioner.lowpass_alpha = 0.1;
  // One-sample outliers held back: above the largest one-sample step of the simulated
  // contacts (explore_property prints it: 2.89 N over --seed 1 --runs 5000) and of a contact made
  // at the 80 mm/s transit speed on 50 kN/m (4 N); the torque's threshold is the force's at the
  // tip's 100 mm. The 40 N spike of the fault matrix is held back.
  conditioner.outlier_force_n = 8.0;
  conditioner.outlier_torque_nm = 0.8;
  // Thresholds above the filtered noise (about 0.013 N on |F|) and above the bias drift
  // between re-zeroings (Fz: about 0.03 N over a 15 s plane), with debounce.
  detector.on_threshold_n = 0.15;
  detector.off_threshold_n = 0.08;
  detector.debounce_on = 3;
  detector.debounce_off = 5;
}

Status ControllerConfig::Validate() const {
  for (Status s : {arm.Validate(), solver.Validate(), conditioner.Validate(), detector.Validate(),
                   explorer.Validate(), teleop.Validate(), limits.Validate(), guard.Validate()}) {
    if (s != Status::kOk) return s;
  }
  if (!cartesian.Valid() || !friction.Valid() || !drift_10min.allFinite() ||
      drift_10min.minCoeff() < 0.0 || !std::isfinite(arm_cycle_s) || arm_cycle_s <= 0.0 ||
      rezero_samples == 0 || !(sensor_period_s > 0.0) || !(force_retract_m >= 0.0) ||
      !std::isfinite(arm_latency_s) || arm_latency_s < 0.0 || !gravity_world.allFinite() ||
      !max_joint_speed.allFinite() || !(max_joint_speed.minCoeff() > 0.0) ||
      !tool_orientation.allFinite() || !angular.Valid() || !(max_tilt_rad >= 0.0) ||
      !(max_tilt_rad <= kMaxTiltRad) ||
      !(tool_orientation * tool_orientation.transpose()).isIdentity(1e-9) ||
      tool_orientation.determinant() < 0.0 || !arm.HasMelfaLayout()) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

}  // namespace tactus
