#include "firmware/core/contact/tip_contact_model.h"

#include "firmware/core/contact/projected_fit.h"

namespace tactus::contact {

bool SlidingModel::Tangent(const Vec3& n, Vec3& tangent, double& length) const {
  const Vec3 in_plane = velocity - velocity.dot(n) * n;
  length = in_plane.norm();
  if (!(length > 1e-6 * velocity.norm()) || !(length > 0.0)) return false;
  tangent = in_plane / length;
  return true;
}

bool FrictionlessModel::Evaluate(const ToolGeometry& tool, const Vec3& n, Basis& k) const {
  k.block<3, 1>(0, 0) = -n;
  k.block<3, 1>(3, 0) = -tool.tip_centre.cross(n);  // p x n = c x n
  return true;
}

void FrictionlessModel::Derivative(const ToolGeometry& tool, const Vec3&, const Vec3& e1,
                                   const Vec3& e2, const Params& q, NormalJacobian& d) const {
  d.block<3, 1>(0, 0) = -q(0) * e1;
  d.block<3, 1>(0, 1) = -q(0) * e2;
  d.block<3, 1>(3, 0) = -q(0) * tool.tip_centre.cross(e1);
  d.block<3, 1>(3, 1) = -q(0) * tool.tip_centre.cross(e2);
}

Mat3 FreeForcePointCovariance(const SolverConfig& config, const Vec3& normal, const Vec3& force) {
  ProjectedFit<FreeForceModel> fit;
  if (!fit.Linearise(FreeForceModel{}, config.tool, normal, force, config.noise.Weights())) {
    return Mat3::Zero();
  }
  return fit.PointCovariance(config.tool.tip_radius);
}

}  // namespace tactus::contact
