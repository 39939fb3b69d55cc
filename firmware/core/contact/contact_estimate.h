// What every contact solver returns.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"

namespace tactus::contact {

struct ContactEstimate {
  Status status = Status::kForceTooSmall;
  Vec3 point = Vec3::Zero();             // contact point on the tip, sensor frame, m
  Vec3 normal = Vec3::Zero();            // outward unit normal of the tip at the point
  Vec3 force = Vec3::Zero();             // contact force on the tip, N (the model's estimate)
  double normal_force = 0.0;             // N, positive when pressing into the tip
  double tangential_force = 0.0;         // N
  double friction_ratio = 0.0;           // tangential / normal
  Mat3 point_covariance = Mat3::Zero();  // m^2, first order at the estimate
  double point_sigma = 0.0;              // sqrt(trace(point_covariance)), m
  double residual_chi2 = 0.0;            // weighted residual of the fit (0 for closed forms)
  std::uint8_t iterations = 0;

  bool ok() const { return status == Status::kOk; }
};

}  // namespace tactus::contact

namespace tactus::contact {

// Splits the estimated contact force into its normal and tangential parts at the normal.
inline void SetForceSplit(ContactEstimate& estimate, const Vec3& force) {
  estimate.force = force;
  estimate.normal_force = -force.dot(estimate.normal);
  estimate.tangential_force = (force + estimate.normal_force * estimate.normal).norm();
  estimate.friction_ratio =
      estimate.normal_force > 0.0 ? estimate.tangential_force / estimate.normal_force : 0.0;
}

inline void SetPointCovariance(ContactEstimate& estimate, const Mat3& covariance) {
  estimate.point_covariance = covariance;
  estimate.point_sigma = std::sqrt(covariance.trace() > 0.0 ? covariance.trace() : 0.0);
}

}  // namespace tactus::contact
