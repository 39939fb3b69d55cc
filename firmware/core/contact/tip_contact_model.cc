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

bool KnownRatioModel::Evaluate(const ToolGeometry& tool, const Vec3& n, Basis& k) const {
  Vec3 t;
  double length = 0.0;
  if (!sliding.Tangent(n, t, length)) return false;
  const Vec3 g = -(n + ratio * t);
  k.block<3, 1>(0, 0) = g;
  k.block<3, 1>(3, 0) = (tool.tip_centre + tool.tip_radius * n).cross(g);
  return true;
}

void KnownRatioModel::Derivative(const ToolGeometry& tool, const Vec3& n, const Vec3& e1,
                                 const Vec3& e2, const Params& q, NormalJacobian& d) const {
  Vec3 t;
  double length = 0.0;
  if (!sliding.Tangent(n, t, length)) {
    d.setZero();
    return;
  }
  // As the sliding model: the unit tangent moves by the part of d(in-plane velocity)
  // = -(v.e) n - (v.n) e orthogonal to t, over the in-plane length.
  const Vec3& v = sliding.velocity;
  const double vn = v.dot(n);
  const Vec3 p = tool.tip_centre + tool.tip_radius * n;
  const Vec3 f = -q(0) * (n + ratio * t);
  const Vec3* basis[2] = {&e1, &e2};
  for (int i = 0; i < 2; ++i) {
    const Vec3& e = *basis[i];
    const Vec3 d_in_plane = -v.dot(e) * n - vn * e;
    const Vec3 d_t = (d_in_plane - t * t.dot(d_in_plane)) / length;
    const Vec3 d_f = -q(0) * (e + ratio * d_t);
    d.block<3, 1>(0, i) = d_f;
    d.block<3, 1>(3, i) = (tool.tip_radius * e).cross(f) + p.cross(d_f);
  }
}

Vec3 KnownRatioModel::Force(const Vec3& n, const Params& q) const {
  Vec3 t;
  double length = 0.0;
  if (!sliding.Tangent(n, t, length)) return -q(0) * n;
  return -q(0) * (n + ratio * t);
}

Mat3 FreeForcePointCovariance(const SolverConfig& config, const Vec3& normal, const Vec3& force) {
  ProjectedFit<FreeForceModel> fit;
  if (!fit.Linearise(FreeForceModel{}, config.tool, normal, force, config.noise.Weights())) {
    return Mat3::Zero();
  }
  return fit.PointCovariance(config.tool.tip_radius);
}

}  // namespace tactus::contact
