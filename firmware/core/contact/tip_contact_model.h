// The measurement model of one contact on the tip, for the fusion solver and for
// first-order covariances:
//   h(n, force) = (force, p x force),  p = c + R n,  |n| = 1
// The unit normal is updated on its sphere through a local tangent basis (e1, e2):
//   n <- normalize(n + d1 e1 + d2 e2)
// and the force through one of three parametrisations:
//   FreeForce     force = f (3 unknowns): friction of any size and direction
//   Sliding       force = -lambda n - tau t(n), t the unit tangent of the tip's sliding
//                 velocity: friction opposes sliding (2 unknowns)
//   Frictionless  force = -lambda n (1 unknown)
#pragma once

#include "common/math.h"
#include "firmware/core/contact/solver_config.h"

namespace tactus::contact {

template <int kForceParams>
struct TipModelState {
  static constexpr int kDim = 2 + kForceParams;
  using Params = Eigen::Matrix<double, kForceParams, 1>;
  using Jacobian = Eigen::Matrix<double, 6, kDim>;
  Vec3 normal;
  Params force_params;
};

// Fills h and its Jacobian with respect to (d1, d2, force parameters) for the free model.
struct FreeForceModel {
  using State = TipModelState<3>;
  static State Init(const Vec3& normal, const Vec3& force) { return {normal, force}; }
  static Vec3 Force(const State& s) { return s.force_params; }
  bool Evaluate(const ToolGeometry& tool, const State& s, const Vec3& e1, const Vec3& e2, Vec6& h,
                State::Jacobian& jacobian) const;
};

struct SlidingModel {
  using State = TipModelState<2>;
  Vec3 velocity;  // the tip's velocity relative to the object, sensor frame
  // Unit tangent of the velocity at the normal n; false when the velocity is (nearly)
  // along n or zero, where the friction direction is undefined.
  bool Tangent(const Vec3& normal, Vec3& tangent, double& length) const;
  State Init(const Vec3& normal, const Vec3& force) const;
  Vec3 Force(const State& s) const;
  bool Evaluate(const ToolGeometry& tool, const State& s, const Vec3& e1, const Vec3& e2, Vec6& h,
                State::Jacobian& jacobian) const;
};

struct FrictionlessModel {
  using State = TipModelState<1>;
  static State Init(const Vec3& normal, const Vec3& force) {
    State s{normal, State::Params::Constant(-force.dot(normal))};
    return s;
  }
  static Vec3 Force(const State& s) { return -s.force_params(0) * s.normal; }
  bool Evaluate(const ToolGeometry& tool, const State& s, const Vec3& e1, const Vec3& e2, Vec6& h,
                State::Jacobian& jacobian) const;
};

// First-order covariance of the contact point (m^2) for a free-force contact with the
// given normal and force: R^2 E C E^T, C the tangent block of the inverse information.
Mat3 FreeForcePointCovariance(const SolverConfig& config, const Vec3& normal, const Vec3& force);

}  // namespace tactus::contact
