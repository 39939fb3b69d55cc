#include "firmware/core/contact/gravity_calibration.h"

#include "common/small_linalg.h"

namespace tactus::contact {

void GravityCalibration::Reset() { *this = GravityCalibration{}; }

Status GravityCalibration::AddPose(const Vec3& gravity_in_sensor, const Wrench& mean_wrench,
                                   const WrenchNoise& sigma) {
  if (!gravity_in_sensor.allFinite() || !AllFinite(mean_wrench)) return Status::kNotFinite;
  if (!sigma.Valid()) return Status::kInvalidArgument;
  Eigen::Matrix<double, 6, kParams> rows = Eigen::Matrix<double, 6, kParams>::Zero();
  rows.block<3, 1>(0, 0) = gravity_in_sensor;
  rows.block<3, 3>(0, 4).setIdentity();
  rows.block<3, 3>(3, 1) = -Skew(gravity_in_sensor);
  rows.block<3, 3>(3, 7).setIdentity();
  const Vec6 weights = sigma.Weights();
  const Vec6 b = mean_wrench.AsVector();
  const Eigen::Matrix<double, 6, kParams> weighted_rows = weights.asDiagonal() * rows;
  normal_.noalias() += rows.transpose().lazyProduct(weighted_rows);
  rhs_.noalias() += weighted_rows.transpose() * b;
  weighted_sq_ += b.cwiseAbs2().dot(weights);
  ++poses_;
  return Status::kOk;
}

Result<CalibrationResult> GravityCalibration::Solve(double max_condition) const {
  CalibrationResult result;
  result.poses = poses_;
  if (poses_ < kMinPoses) return {Status::kNotEnoughData, result};

  // Condition of the scaled problem, so units (kg against N*m) do not decide it.
  const Eigen::Matrix<double, kParams, 1> scale =
      normal_.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Eigen::Matrix<double, kParams, kParams> scaled =
      scale.asDiagonal() * normal_ * scale.asDiagonal();
  Eigen::Matrix<double, kParams, 1> values;
  Eigen::Matrix<double, kParams, kParams> vectors;
  SymmetricEigen(scaled, values, vectors);
  const double smallest = values(0);
  const double largest = values(kParams - 1);
  result.condition = smallest > 0.0 ? std::sqrt(largest / smallest) : 1e300;
  if (!(result.condition <= max_condition)) return {Status::kIllPosed, result};

  // Solve in the scaled basis: scaled^-1 = V diag(1/lambda) V^T.
  // (lazyProduct: coefficient-based, no blocked GEMM with its heap fallback.)
  const Eigen::Matrix<double, kParams, kParams> weighted_vectors =
      vectors * values.cwiseInverse().asDiagonal();
  const Eigen::Matrix<double, kParams, kParams> scaled_inverse =
      weighted_vectors.lazyProduct(vectors.transpose());
  result.covariance = scale.asDiagonal() * scaled_inverse * scale.asDiagonal();
  const Eigen::Matrix<double, kParams, 1> theta = result.covariance * rhs_;

  result.gravity.mass = theta(0);
  result.gravity.mass_moment = theta.segment<3>(1);
  result.gravity.force_offset = theta.segment<3>(4);
  result.gravity.torque_offset = theta.segment<3>(7);
  const Eigen::Matrix<double, kParams, 1> normal_theta = normal_.lazyProduct(theta);
  const double chi2 = weighted_sq_ - 2.0 * theta.dot(rhs_) + theta.dot(normal_theta);
  const double dof = 6.0 * poses_ - kParams;
  result.chi2_per_dof = (chi2 > 0.0 ? chi2 : 0.0) / dof;
  return result;
}

}  // namespace tactus::contact
