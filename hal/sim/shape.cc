#include "hal/sim/shape.h"

namespace tactus::sim {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

SurfaceQuery SphereShape::Query(const Vec3& p) const {
  const Vec3 d = p - centre_;
  const double n = d.norm();
  SurfaceQuery out;
  out.distance = n - radius_;
  out.normal = n > 1e-12 ? Vec3(d / n) : Vec3::UnitZ();
  return out;
}

Bounds SphereShape::Box() const {
  const Vec3 r = Vec3::Constant(radius_);
  return {centre_ - r, centre_ + r};
}

double SphereShape::Volume() const { return 4.0 / 3.0 * kPi * radius_ * radius_ * radius_; }

double SphereShape::SectionRadius(double z) const {
  const double h = z - centre_.z();
  return std::abs(h) <= radius_ ? std::sqrt(radius_ * radius_ - h * h) : -1.0;
}

SurfaceQuery RoundedBoxShape::Query(const Vec3& p) const {
  const Vec3 local = p - Vec3(0.0, 0.0, half_.z());
  const Vec3 core = half_ - Vec3::Constant(rounding_);
  const Vec3 q = local.cwiseAbs() - core;
  const Vec3 outside = q.cwiseMax(0.0);
  const double outside_norm = outside.norm();
  Eigen::Index axis = 0;
  const double inside = std::fmin(q.maxCoeff(&axis), 0.0);
  SurfaceQuery out;
  out.distance = outside_norm + inside - rounding_;
  Vec3 sign(local.x() < 0.0 ? -1.0 : 1.0, local.y() < 0.0 ? -1.0 : 1.0,
            local.z() < 0.0 ? -1.0 : 1.0);
  if (outside_norm > 1e-12) {
    out.normal = sign.cwiseProduct(outside) / outside_norm;
  } else {
    out.normal = Vec3::Zero();
    out.normal(axis) = sign(axis);
  }
  return out;
}

Bounds RoundedBoxShape::Box() const {
  return {Vec3(-half_.x(), -half_.y(), 0.0), Vec3(half_.x(), half_.y(), 2.0 * half_.z())};
}

double RoundedBoxShape::Volume() const {
  // Minkowski sum of the core box with a ball: box + faces' slabs + edges' quarter
  // cylinders + corners' ball.
  const Vec3 c = 2.0 * (half_ - Vec3::Constant(rounding_));
  const double r = rounding_;
  const double box = c.x() * c.y() * c.z();
  const double slabs = 2.0 * r * (c.x() * c.y() + c.y() * c.z() + c.x() * c.z());
  const double edges = kPi * r * r * (c.x() + c.y() + c.z());
  const double ball = 4.0 / 3.0 * kPi * r * r * r;
  return box + slabs + edges + ball;
}

}  // namespace tactus::sim
