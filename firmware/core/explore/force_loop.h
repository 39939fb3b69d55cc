// The follow's force loop: a PI admittance along the contact normal that regulates the
// normal force to its setpoint while the tip slides, and the plane's height held by a
// proportional loop. Allocation-free; one per follow, reset as a plane starts.
//
// The normal speed (m/s, along the outward normal: positive backs out) is
//     v_n = s (Kp e + Ki I),   e = F - F_set,   I = integral of e, |Ki I| <= kWindupSpeed,
// with s = min(1, k_ref / k) scaling both gains down on contacts stiffer than k_ref, so that
// the loop's gain Kp k stays at most Kp k_ref (the presses measure k). The integral takes up
// the steady pull of a surface curving away from the tip.
#pragma once

#include <cmath>

namespace tactus::explore {

struct ForceLoopGains {
  double setpoint_n = 1.5;
  double proportional = 0.004;          // m/s per N of force error (admittance)
  double integral = 0.02;               // m/s per N*s
  double reference_stiffness = 4000.0;  // N/m
};

class ForceLoop {
 public:
  // The integral's share of the normal speed never passes this (m/s).
  static constexpr double kWindupSpeed = 0.01;
  // Far from the setpoint the tangent speed drops in proportion, down to this share.
  static constexpr double kLeastTangentShare = 0.3;
  // The plane's height: corrected over this time constant, at most this fast.
  static constexpr double kHeightTimeS = 0.05;
  static constexpr double kMaxHeightSpeed = 0.01;  // m/s

  explicit ForceLoop(const ForceLoopGains& gains = {}) : gains_(gains) {}
  void set_gains(const ForceLoopGains& gains) { gains_ = gains; }
  void Reset() { integral_ = 0.0; }

  // One cycle: the force along the normal, the cycle's time and the contact stiffness
  // (> 0). Returns the normal speed; error() and TangentShare() describe the same cycle.
  double Update(double normal_force_n, double dt, double stiffness) {
    error_ = normal_force_n - gains_.setpoint_n;
    const double windup = kWindupSpeed / gains_.integral;
    integral_ = std::fmax(-windup, std::fmin(windup, integral_ + error_ * dt));
    const double schedule = std::fmin(1.0, gains_.reference_stiffness / stiffness);
    return schedule * (gains_.proportional * error_ + gains_.integral * integral_);
  }
  double error() const { return error_; }
  double integral() const { return integral_; }
  // The share of the tangent speed kept at this cycle's force error.
  double TangentShare() const {
    return std::fmax(kLeastTangentShare, 1.0 - std::abs(error_) / gains_.setpoint_n);
  }
  // The vertical speed that holds the tip at the plane's height.
  static double HeightSpeed(double plane_z, double z) {
    return std::fmax(-kMaxHeightSpeed, std::fmin(kMaxHeightSpeed, (plane_z - z) / kHeightTimeS));
  }

 private:
  ForceLoopGains gains_;
  double integral_ = 0.0;
  double error_ = 0.0;
};

}  // namespace tactus::explore
