#include "firmware/core/contact/projected_fit.h"

namespace tactus::contact {

template <>
bool ProjectedFit<FreeForceModel>::Compute(const FreeForceModel&, const ToolGeometry& tool,
                                           const Vec3& n, const Vec6* z, const Params* given_q,
                                           const Vec6& weights, bool derivatives) {
  normal = n;
  const Vec3 p = tool.tip_centre + tool.tip_radius * n;
  const Vec3 wf = weights.head<3>();
  const Vec3 wt = weights.tail<3>();

  // M = W_F + [p]x^T W_T [p]x
  Mat3 m;
  const double xx = p.x() * p.x(), yy = p.y() * p.y(), zz = p.z() * p.z();
  m(0, 0) = wf(0) + wt(1) * zz + wt(2) * yy;
  m(1, 1) = wf(1) + wt(0) * zz + wt(2) * xx;
  m(2, 2) = wf(2) + wt(0) * yy + wt(1) * xx;
  m(0, 1) = m(1, 0) = -wt(2) * p.x() * p.y();
  m(0, 2) = m(2, 0) = -wt(1) * p.x() * p.z();
  m(1, 2) = m(2, 1) = -wt(0) * p.y() * p.z();
  Cholesky<3> factor;
  if (!factor.Factor(m)) return false;

  Vec3 residual_torque = Vec3::Zero();
  if (given_q != nullptr) {
    q = *given_q;
    cost = 0.0;
  } else {
    const Vec3 measured_force = z->head<3>();
    const Vec3 torque = z->tail<3>();
    // K^T W z = W_F F + [p]x^T W_T T = W_F F + (W_T T) x p
    Eigen::Matrix<double, 3, 1> rhs =
        wf.cwiseProduct(measured_force) + wt.cwiseProduct(torque).cross(p);
    factor.Solve(rhs);
    q = rhs;
    const Vec3 residual_force = measured_force - q;
    residual_torque = torque - p.cross(q);
    cost = residual_force.cwiseAbs2().dot(wf) + residual_torque.cwiseAbs2().dot(wt);
  }
  force = q;
  if (!derivatives) return std::isfinite(cost);
  TangentBasis(n, e1, e2);

  // D = [0; A], A = R [e1 x q, e2 x q]
  const Vec3 a1 = tool.tip_radius * e1.cross(q);
  const Vec3 a2 = tool.tip_radius * e2.cross(q);
  const Vec3 wa1 = wt.cwiseProduct(a1);
  const Vec3 wa2 = wt.cwiseProduct(a2);
  // K^T W D = [p]x^T W_T A: columns (W_T a_i) x p
  Eigen::Matrix<double, 3, 2> cross;
  cross.col(0) = wa1.cross(p);
  cross.col(1) = wa2.cross(p);
  Eigen::Matrix<double, 3, 2> solved = cross;
  factor.Solve(solved);
  schur(0, 0) = a1.dot(wa1) - cross.col(0).dot(solved.col(0));
  schur(1, 1) = a2.dot(wa2) - cross.col(1).dot(solved.col(1));
  schur(0, 1) = schur(1, 0) = a1.dot(wa2) - cross.col(0).dot(solved.col(1));
  gradient(0) = wa1.dot(residual_torque);
  gradient(1) = wa2.dot(residual_torque);
  return std::isfinite(cost) && schur.allFinite();
}

template <>
bool ProjectedFit<SlidingModel>::Compute(const SlidingModel& model, const ToolGeometry& tool,
                                         const Vec3& n, const Vec6* z, const Params* given_q,
                                         const Vec6& weights, bool derivatives) {
  if (given_q != nullptr) return false;  // the sliding model always solves its force
  normal = n;
  Vec3 t;
  double length = 0.0;
  if (!model.Tangent(n, t, length)) return false;
  const Vec3 p = tool.tip_centre + tool.tip_radius * n;
  const Vec3 wf = weights.head<3>();
  const Vec3 wt = weights.tail<3>();

  // K columns: force parts g0 = -n, g1 = -t; torque parts h = p x g.
  const Vec3 g0 = -n, g1 = -t;
  const Vec3 h0 = -tool.tip_centre.cross(n);  // p x n = c x n
  const Vec3 h1 = -p.cross(t);
  const Vec3 wg0 = wf.cwiseProduct(g0), wg1 = wf.cwiseProduct(g1);
  const Vec3 wh0 = wt.cwiseProduct(h0), wh1 = wt.cwiseProduct(h1);
  const double m00 = g0.dot(wg0) + h0.dot(wh0);
  const double m11 = g1.dot(wg1) + h1.dot(wh1);
  const double m01 = g0.dot(wg1) + h0.dot(wh1);
  const double det = m00 * m11 - m01 * m01;
  if (!(det > 1e-15 * m00 * m11)) return false;
  const double inv00 = m11 / det, inv11 = m00 / det, inv01 = -m01 / det;

  const Vec3 measured_force = z->head<3>();
  const Vec3 torque = z->tail<3>();
  const double b0 = wg0.dot(measured_force) + wh0.dot(torque);
  const double b1 = wg1.dot(measured_force) + wh1.dot(torque);
  q(0) = inv00 * b0 + inv01 * b1;
  q(1) = inv01 * b0 + inv11 * b1;
  const Vec3 f = q(0) * g0 + q(1) * g1;
  force = f;
  const Vec3 residual_force = measured_force - f;
  const Vec3 residual_torque = torque - (q(0) * h0 + q(1) * h1);
  cost = residual_force.cwiseAbs2().dot(wf) + residual_torque.cwiseAbs2().dot(wt);
  if (!derivatives) return std::isfinite(cost);
  TangentBasis(n, e1, e2);

  // D columns: d_f = -lambda e - tau dt, d_T = R e x f + p x d_f, where the unit
  // tangent moves by the part of d(in-plane velocity) = -(v.e) n - (v.n) e orthogonal
  // to t, over the in-plane length.
  const Vec3& v = model.velocity;
  const double vn = v.dot(n);
  Vec3 df[2], dt[2];
  const Vec3* basis[2] = {&e1, &e2};
  for (int i = 0; i < 2; ++i) {
    const Vec3& e = *basis[i];
    const Vec3 d_in_plane = -v.dot(e) * n - vn * e;
    const Vec3 d_t = (d_in_plane - t * t.dot(d_in_plane)) / length;
    df[i] = -q(0) * e - q(1) * d_t;
    dt[i] = tool.tip_radius * e.cross(f) + p.cross(df[i]);
  }
  double c[2][2];    // K^T W D: c[j][i] = K_j . W D_i
  double s_in[2];    // (K^T W K)^-1 K^T W D, column by column below
  double dwd[2][2];  // D^T W D
  for (int i = 0; i < 2; ++i) {
    const Vec3 wdf = wf.cwiseProduct(df[i]);
    const Vec3 wdt = wt.cwiseProduct(dt[i]);
    c[0][i] = g0.dot(wdf) + h0.dot(wdt);
    c[1][i] = g1.dot(wdf) + h1.dot(wdt);
    for (int j = 0; j < 2; ++j) dwd[j][i] = df[j].dot(wdf) + dt[j].dot(wdt);
    gradient(i) = wdf.dot(residual_force) + wdt.dot(residual_torque);
  }
  for (int a = 0; a < 2; ++a) {
    for (int b = a; b < 2; ++b) {
      s_in[0] = inv00 * c[0][b] + inv01 * c[1][b];
      s_in[1] = inv01 * c[0][b] + inv11 * c[1][b];
      schur(a, b) = dwd[a][b] - (c[0][a] * s_in[0] + c[1][a] * s_in[1]);
      schur(b, a) = schur(a, b);
    }
  }
  return std::isfinite(cost) && schur.allFinite();
}

}  // namespace tactus::contact
