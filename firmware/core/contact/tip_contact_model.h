// The measurement model of one contact on the tip, for the fusion solver and for
// first-order covariances. The contact force enters linearly:
//   h(n, q) = K(n) q,   K = [G(n); [p]x G(n)],   p = c + R n,   |n| = 1,
// with G the force parametrisation (contact force f = G q):
//   FreeForceModel     G = I              q = f: friction of any size and direction
//   SlidingModel       G = [-n, -t(n)]    q = (normal, friction) force; t the unit
//                                         tangent of the tip's sliding velocity, so
//                                         friction opposes sliding
//   FrictionlessModel  G = -n             q = normal force
//   KnownRatioModel    G = -(n + mu t(n)) q = normal force; sliding with a known
//                                         friction ratio mu (learned on the object)
// The normal moves on its sphere through a local tangent basis (e1, e2):
//   n <- normalize(n + d1 e1 + d2 e2).
// Each model gives K(n) and D = dh/dd (6x2) at fixed q (the sliding model's are written
// out in projected_fit.cc).
#pragma once

#include "common/math.h"
#include "firmware/core/contact/solver_config.h"

namespace tactus::contact {

using NormalJacobian = Eigen::Matrix<double, 6, 2>;

// K and D of the free and sliding models are written out in closed form in
// ProjectedFit<...>::Compute (projected_fit.cc); these structs carry their sizes and data.
struct FreeForceModel {
  static constexpr int kForceParams = 3;
  using Basis = Eigen::Matrix<double, 6, kForceParams>;
  using Params = Eigen::Matrix<double, kForceParams, 1>;
};

struct SlidingModel {
  static constexpr int kForceParams = 2;
  using Basis = Eigen::Matrix<double, 6, kForceParams>;
  using Params = Eigen::Matrix<double, kForceParams, 1>;
  Vec3 velocity;  // the tip's velocity relative to the object, sensor frame

  // Unit tangent of the velocity at normal n; false when the velocity is (nearly)
  // along n or zero, where the friction direction is undefined.
  bool Tangent(const Vec3& n, Vec3& tangent, double& length) const;
};

struct FrictionlessModel {
  static constexpr int kForceParams = 1;
  using Basis = Eigen::Matrix<double, 6, kForceParams>;
  using Params = Eigen::Matrix<double, kForceParams, 1>;
  bool Evaluate(const ToolGeometry& tool, const Vec3& n, Basis& k) const;
  void Derivative(const ToolGeometry& tool, const Vec3& n, const Vec3& e1, const Vec3& e2,
                  const Params& q, NormalJacobian& d) const;
  Vec3 Force(const Vec3& n, const Params& q) const { return -q(0) * n; }
};

// Sliding with a known friction ratio: the force alone fixes the normal (in the plane of
// the force and the velocity, turned from the force by atan(mu)), so the torque, whose
// drift since the last re-zeroing grows to a few mN*m within a plane, only refines it.
struct KnownRatioModel {
  static constexpr int kForceParams = 1;
  using Basis = Eigen::Matrix<double, 6, kForceParams>;
  using Params = Eigen::Matrix<double, kForceParams, 1>;
  SlidingModel sliding;  // the velocity relative to the object, sensor frame
  double ratio = 0.0;    // friction over normal force

  bool Evaluate(const ToolGeometry& tool, const Vec3& n, Basis& k) const;
  void Derivative(const ToolGeometry& tool, const Vec3& n, const Vec3& e1, const Vec3& e2,
                  const Params& q, NormalJacobian& d) const;
  Vec3 Force(const Vec3& n, const Params& q) const;
};

// First-order covariance of the contact point (m^2) for a free-force contact with the
// given normal and force: R^2 E S^-1 E^T, S the Schur complement of the information
// on the tangent coordinates (the force eliminated).
Mat3 FreeForcePointCovariance(const SolverConfig& config, const Vec3& normal, const Vec3& force);

}  // namespace tactus::contact
