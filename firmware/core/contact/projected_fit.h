// One linearisation of the tip-contact fit by variable projection (Golub and Pereyra):
// the force parameters q enter linearly, so at a given normal n they are solved in
// closed form, and Gauss-Newton runs on the two tangent coordinates alone with
//   S = D^T W D - (D^T W K)(K^T W K)^-1 (K^T W D),   g = D^T W r,   step = S^-1 g
// (the gradient in q vanishes at the optimal q). S is also the information on the
// tangent coordinates with the force eliminated, so S^-1 is their covariance.
#pragma once

#include "common/small_linalg.h"
#include "firmware/core/contact/tip_contact_model.h"

namespace tactus::contact {

template <typename Model>
struct ProjectedFit {
  static constexpr int kM = Model::kForceParams;
  using Params = typename Model::Params;

  Vec3 normal, e1, e2;
  Params q;                  // force parameters
  Vec3 force;                // the contact force they give
  Eigen::Matrix2d schur;     // S
  Eigen::Vector2d gradient;  // D^T W r
  double cost = 0.0;         // r^T W r

  // At normal n: the optimal q for the measured wrench z (given_q == nullptr), or the
  // given q; then residual, cost, S and g. False where the model is undefined or the
  // force is not determined.
  bool Linearise(const Model& model, const ToolGeometry& tool, const Vec3& n, const Vec6& z,
                 const Vec6& weights) {
    return Compute(model, tool, n, &z, nullptr, weights, true);
  }
  // Only q, the force and the cost (S, g, e1, e2 are left as they were): for a last
  // step, whose covariance the previous linearisation gives to first order.
  bool CostOnly(const Model& model, const ToolGeometry& tool, const Vec3& n, const Vec6& z,
                const Vec6& weights) {
    return Compute(model, tool, n, &z, nullptr, weights, false);
  }
  bool Linearise(const Model& model, const ToolGeometry& tool, const Vec3& n,
                 const Vec3& given_force, const Vec6& weights) {
    Params given;
    if constexpr (kM == 3) {
      given = given_force;
    } else {
      return false;  // only the free model takes a force as it is
    }
    return Compute(model, tool, n, nullptr, &given, weights, true);
  }

  Mat3 PointCovariance(double tip_radius) const {
    Eigen::Matrix2d inverse;
    const double det = schur(0, 0) * schur(1, 1) - schur(0, 1) * schur(1, 0);
    if (!(det > 0.0)) return Mat3::Zero();
    inverse << schur(1, 1), -schur(0, 1), -schur(1, 0), schur(0, 0);
    inverse /= det;
    Eigen::Matrix<double, 3, 2> basis;
    basis << e1, e2;
    return tip_radius * tip_radius * basis * inverse * basis.transpose();
  }

 private:
  bool Compute(const Model& model, const ToolGeometry& tool, const Vec3& n, const Vec6* z,
               const Params* given_q, const Vec6& weights, bool derivatives) {
    normal = n;
    typename Model::Basis k;
    if (!model.Evaluate(tool, n, k)) return false;
    const typename Model::Basis wk = weights.asDiagonal() * k;
    const Eigen::Matrix<double, kM, kM> kwk = k.transpose() * wk;
    Cholesky<kM> factor;
    if (!factor.Factor(kwk)) return false;
    Vec6 residual = Vec6::Zero();
    if (given_q != nullptr) {
      q = *given_q;
    } else {
      q = wk.transpose() * (*z);
      factor.Solve(q);
      residual = *z - k * q;
    }
    cost = residual.cwiseAbs2().dot(weights);
    force = model.Force(n, q);
    if (!derivatives) return std::isfinite(cost);
    TangentBasis(n, e1, e2);
    NormalJacobian d;
    model.Derivative(tool, n, e1, e2, q, d);
    const NormalJacobian wd = weights.asDiagonal() * d;
    Eigen::Matrix<double, kM, 2> cross = k.transpose() * wd;  // K^T W D
    const Eigen::Matrix<double, kM, 2> kw_d = cross;
    factor.Solve(cross);  // (K^T W K)^-1 K^T W D
    schur = d.transpose() * wd - kw_d.transpose() * cross;
    gradient = wd.transpose() * residual;
    return std::isfinite(cost) && schur.allFinite();
  }
};

// The free and sliding models in closed form (projected_fit.cc): their K is made of
// unit vectors and cross products, so every block is a few dot and cross products, about
// half the work of the general form above (which the frictionless model uses).
template <>
bool ProjectedFit<SlidingModel>::Compute(const SlidingModel& model, const ToolGeometry& tool,
                                         const Vec3& n, const Vec6* z, const Params* given_q,
                                         const Vec6& weights, bool derivatives);
template <>
bool ProjectedFit<FreeForceModel>::Compute(const FreeForceModel& model, const ToolGeometry& tool,
                                           const Vec3& n, const Vec6* z, const Params* given_q,
                                           const Vec6& weights, bool derivatives);

}  // namespace tactus::contact
