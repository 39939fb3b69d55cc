// Fixed-size Eigen aliases and the few geometric helpers every module needs.
// Everything is double precision: the Cortex-M7 target has a double FPU, and host and
// target must agree to 1e-9 relative on the same inputs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace tactus {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;
using Iso3 = Eigen::Isometry3d;

// Standard gravity, m/s^2.
inline constexpr double kStandardGravity = 9.80665;

// A force (N) and a torque (N*m) about a stated origin, in a stated frame.
struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();

  static Wrench FromVector(const Vec6& v) { return {v.head<3>(), v.tail<3>()}; }
  Vec6 AsVector() const {
    Vec6 v;
    v << force, torque;
    return v;
  }
  Wrench operator+(const Wrench& o) const { return {force + o.force, torque + o.torque}; }
  Wrench operator-(const Wrench& o) const { return {force - o.force, torque - o.torque}; }
  Wrench operator*(double s) const { return {force * s, torque * s}; }
};

inline bool AllFinite(const Vec3& v) { return v.allFinite(); }
inline bool AllFinite(const Wrench& w) { return w.force.allFinite() && w.torque.allFinite(); }

// The cross-product matrix: Skew(a) * b == a.cross(b).
inline Mat3 Skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

// The rotation a rotation vector stands for (its direction the axis, its norm the angle, rad):
// the identity for the zero vector.
inline Mat3 RotationFromVector(const Vec3& v) {
  const double angle = v.norm();
  if (angle == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

// Two unit vectors that complete the unit vector n to a right-handed orthonormal basis.
inline void TangentBasis(const Vec3& n, Vec3& e1, Vec3& e2) {
  const Vec3 helper = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  e1 = helper.cross(n).normalized();
  e2 = n.cross(e1);
}

}  // namespace tactus
