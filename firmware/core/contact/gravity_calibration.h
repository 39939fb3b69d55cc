// Least-squares estimate of the 10 tool-gravity parameters (ToolGravity) from static
// poses: for each pose the gravity vector in the sensor frame and the mean contact-free
// wrench. Each pose adds 6 rows, linear in (m, m c, F0, T0):
//   F = [g  0      I  0] theta,   T = [0  -[g]x  0  I] theta
// The normal equations are accumulated in place (no storage per pose), so any number of
// poses fits in a fixed 10x10. Needs 3 or more orientations with gravity spread in at
// least two directions; an ill-posed set is refused with a status, not solved badly.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/contact/tool_gravity.h"
#include "firmware/core/contact/wrench_noise.h"

namespace tactus::contact {

struct CalibrationResult {
  ToolGravity gravity;
  Eigen::Matrix<double, 10, 10> covariance = Eigen::Matrix<double, 10, 10>::Zero();
  double condition = 0.0;     // of the unit-diagonal normal matrix (1 = perfectly spread)
  double chi2_per_dof = 0.0;  // weighted residual; near 1 when the noise model is right
  std::uint32_t poses = 0;

  // Standard errors, in the order m, m c (3), F0 (3), T0 (3).
  Eigen::Matrix<double, 10, 1> StandardErrors() const {
    return covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  }
};

class GravityCalibration {
 public:
  static constexpr int kParams = 10;
  static constexpr std::uint32_t kMinPoses = 3;

  void Reset();
  // sigma: the noise of mean_wrench (per axis), which weights the pose's rows.
  Status AddPose(const Vec3& gravity_in_sensor, const Wrench& mean_wrench,
                 const WrenchNoise& sigma);
  // kNotEnoughData below kMinPoses; kIllPosed when the condition number exceeds
  // max_condition (the poses do not separate the parameters).
  Result<CalibrationResult> Solve(double max_condition = 1e4) const;
  std::uint32_t poses() const { return poses_; }

 private:
  Eigen::Matrix<double, kParams, kParams> normal_ = Eigen::Matrix<double, kParams, kParams>::Zero();
  Eigen::Matrix<double, kParams, 1> rhs_ = Eigen::Matrix<double, kParams, 1>::Zero();
  double weighted_sq_ = 0.0;  // sum of w b^2, for the residual
  std::uint32_t poses_ = 0;
};

}  // namespace tactus::contact
