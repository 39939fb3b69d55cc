#include "firmware/core/contact/tip_contact_model.h"

#include "common/small_linalg.h"

namespace tactus::contact {
namespace {

Vec3 PointOf(const ToolGeometry& tool, const Vec3& normal) {
  return tool.tip_centre + tool.tip_radius * normal;
}

}  // namespace

bool FreeForceModel::Evaluate(const ToolGeometry& tool, const State& s, const Vec3& e1,
                              const Vec3& e2, Vec6& h, State::Jacobian& jacobian) const {
  const Vec3 p = PointOf(tool, s.normal);
  const Vec3& f = s.force_params;
  h << f, p.cross(f);
  jacobian.setZero();
  jacobian.block<3, 3>(0, 2).setIdentity();
  jacobian.block<3, 1>(3, 0) = tool.tip_radius * e1.cross(f);
  jacobian.block<3, 1>(3, 1) = tool.tip_radius * e2.cross(f);
  jacobian.block<3, 3>(3, 2) = Skew(p);
  return true;
}

bool SlidingModel::Tangent(const Vec3& normal, Vec3& tangent, double& length) const {
  const Vec3 in_plane = velocity - velocity.dot(normal) * normal;
  length = in_plane.norm();
  if (!(length > 1e-6 * velocity.norm()) || !(length > 0.0)) return false;
  tangent = in_plane / length;
  return true;
}

SlidingModel::State SlidingModel::Init(const Vec3& normal, const Vec3& force) const {
  Vec3 t;
  double length = 0.0;
  State s{normal, State::Params::Zero()};
  s.force_params(0) = -force.dot(normal);
  if (Tangent(normal, t, length)) s.force_params(1) = -force.dot(t);
  return s;
}

Vec3 SlidingModel::Force(const State& s) const {
  Vec3 t = Vec3::Zero();
  double length = 0.0;
  static_cast<void>(Tangent(s.normal, t, length));
  return -s.force_params(0) * s.normal - s.force_params(1) * t;
}

bool SlidingModel::Evaluate(const ToolGeometry& tool, const State& s, const Vec3& e1,
                            const Vec3& e2, Vec6& h, State::Jacobian& jacobian) const {
  Vec3 t;
  double length = 0.0;
  if (!Tangent(s.normal, t, length)) return false;
  const double lambda = s.force_params(0);
  const double tau = s.force_params(1);
  const Vec3 p = PointOf(tool, s.normal);
  const Vec3 f = -lambda * s.normal - tau * t;
  h << f, p.cross(f);
  const double vn = velocity.dot(s.normal);
  const Vec3* basis[2] = {&e1, &e2};
  for (int i = 0; i < 2; ++i) {
    const Vec3& e = *basis[i];
    // d(in-plane velocity) = -(v.e) n - (v.n) e; the unit tangent moves by its
    // component orthogonal to t, divided by the in-plane length.
    const Vec3 d_in_plane = -velocity.dot(e) * s.normal - vn * e;
    const Vec3 d_t = (d_in_plane - t * t.dot(d_in_plane)) / length;
    const Vec3 d_f = -lambda * e - tau * d_t;
    jacobian.block<3, 1>(0, i) = d_f;
    jacobian.block<3, 1>(3, i) = tool.tip_radius * e.cross(f) + p.cross(d_f);
  }
  jacobian.block<3, 1>(0, 2) = -s.normal;
  jacobian.block<3, 1>(0, 3) = -t;
  jacobian.block<3, 1>(3, 2) = -p.cross(s.normal);
  jacobian.block<3, 1>(3, 3) = -p.cross(t);
  return true;
}

bool FrictionlessModel::Evaluate(const ToolGeometry& tool, const State& s, const Vec3& e1,
                                 const Vec3& e2, Vec6& h, State::Jacobian& jacobian) const {
  const double lambda = s.force_params(0);
  const Vec3 p = PointOf(tool, s.normal);
  const Vec3 f = -lambda * s.normal;
  h << f, p.cross(f);
  const Vec3 d_f1 = -lambda * e1;
  const Vec3 d_f2 = -lambda * e2;
  jacobian.block<3, 1>(0, 0) = d_f1;
  jacobian.block<3, 1>(0, 1) = d_f2;
  jacobian.block<3, 1>(0, 2) = -s.normal;
  jacobian.block<3, 1>(3, 0) = tool.tip_radius * e1.cross(f) + p.cross(d_f1);
  jacobian.block<3, 1>(3, 1) = tool.tip_radius * e2.cross(f) + p.cross(d_f2);
  jacobian.block<3, 1>(3, 2) = -p.cross(s.normal);
  return true;
}

Mat3 FreeForcePointCovariance(const SolverConfig& config, const Vec3& normal, const Vec3& force) {
  Vec3 e1, e2;
  TangentBasis(normal, e1, e2);
  Vec6 h;
  FreeForceModel::State::Jacobian jacobian;
  FreeForceModel model;
  static_cast<void>(
      model.Evaluate(config.tool, FreeForceModel::Init(normal, force), e1, e2, h, jacobian));
  const Eigen::Matrix<double, 5, 5> information =
      jacobian.transpose() * config.noise.Weights().asDiagonal() * jacobian;
  Eigen::Matrix<double, 5, 2> solved = Eigen::Matrix<double, 5, 2>::Identity();
  if (!CholeskySolve(information, solved)) return Mat3::Zero();
  Eigen::Matrix<double, 3, 2> basis;
  basis << e1, e2;
  const double r = config.tool.tip_radius;
  return r * r * basis * solved.topRows<2>() * basis.transpose();
}

}  // namespace tactus::contact
