// Synthetic contacts for tests and benchmarks: the exact wrench a single point contact
// on the tip (or on the shaft) produces, written independently of the solvers.
#pragma once

#include "common/math.h"
#include "common/random.h"
#include "firmware/core/contact/tool_geometry.h"
#include "firmware/core/contact/wrench_noise.h"

namespace tactus::testing {

// A contact on the tip sphere at outward normal n. The tip slides along `slide`
// (tangent at n) relative to the object, so kinetic friction mu opposes it:
// force = lambda (-n - mu s), scaled to |force| = force_n.
inline Wrench TipContactWrench(const contact::ToolGeometry& tool, const Vec3& n, const Vec3& slide,
                               double force_n, double mu) {
  const Vec3 s = (slide - slide.dot(n) * n).normalized();
  const double lambda = force_n / std::sqrt(1.0 + mu * mu);
  const Vec3 force = lambda * (-n - mu * s);
  const Vec3 point = tool.tip_centre + tool.tip_radius * n;
  return {force, point.cross(force)};
}

// A contact on the shaft's surface at `height` (m, along the axis from the sensor),
// around it at `azimuth` (rad), pushing inwards with the force tilted by up to mu.
inline Wrench ShaftContactWrench(const contact::ToolGeometry& tool, double height, double azimuth,
                                 double force_n, double mu, const Vec3& slide_hint) {
  const Vec3 axis = tool.Axis();
  Vec3 e1, e2;
  TangentBasis(axis, e1, e2);
  const Vec3 radial = std::cos(azimuth) * e1 + std::sin(azimuth) * e2;
  const Vec3 point = height * axis + tool.shaft_radius * radial;
  const Vec3 s = (slide_hint - slide_hint.dot(radial) * radial).normalized();
  const double lambda = force_n / std::sqrt(1.0 + mu * mu);
  const Vec3 force = lambda * (-radial - mu * s);
  return {force, point.cross(force)};
}

// A uniformly random unit vector with n . axis >= min_cos.
inline Vec3 RandomNormalInCap(Random& random, const Vec3& axis, double min_cos) {
  Vec3 e1, e2;
  TangentBasis(axis, e1, e2);
  const double z = random.Uniform(min_cos, 1.0);
  const double phi = random.Uniform(0.0, 2.0 * 3.14159265358979323846);
  const double r = std::sqrt(1.0 - z * z);
  return z * axis + r * std::cos(phi) * e1 + r * std::sin(phi) * e2;
}

// A uniformly random unit tangent at n.
inline Vec3 RandomTangent(Random& random, const Vec3& n) {
  Vec3 e1, e2;
  TangentBasis(n, e1, e2);
  const double phi = random.Uniform(0.0, 2.0 * 3.14159265358979323846);
  return std::cos(phi) * e1 + std::sin(phi) * e2;
}

inline Wrench AddNoise(Random& random, const Wrench& w, const contact::WrenchNoise& noise) {
  Wrench out = w;
  for (int i = 0; i < 3; ++i) {
    out.force(i) += random.Normal(0.0, noise.force_sigma(i));
    out.torque(i) += random.Normal(0.0, noise.torque_sigma(i));
  }
  return out;
}

}  // namespace tactus::testing
