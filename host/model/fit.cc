#include "host/model/fit.h"

#include <Eigen/Dense>
#include <cmath>

namespace tactus::host::model {
namespace {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

// Levenberg-Marquardt on residuals(x) -> r (numerical Jacobian, central differences). The
// normal equations are summed row by row in fixed size: no dynamic matrix product.
template <int N, typename Residuals>
Vec<N> Minimise(Vec<N> x, std::size_t count, const Residuals& residuals, int iterations = 50) {
  const auto n = static_cast<Eigen::Index>(count);
  Eigen::VectorXd r(n), rp(n), rm(n);
  Eigen::Matrix<double, Eigen::Dynamic, N> j(n, N);
  residuals(x, r);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    for (int k = 0; k < N; ++k) {
      const double h = 1e-7 * std::max(1.0, std::abs(x(k)));
      Vec<N> xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      residuals(xp, rp);
      residuals(xm, rm);
      j.col(k) = (rp - rm) / (2.0 * h);
    }
    Eigen::Matrix<double, N, N> jtj = Eigen::Matrix<double, N, N>::Zero();
    Vec<N> g = Vec<N>::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vec<N> row = j.row(i).transpose();
      jtj.noalias() += row * row.transpose();
      g += row * r(i);
    }
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::Matrix<double, N, N> a = jtj;
      a.diagonal() *= 1.0 + lambda;
      const Vec<N> step = a.ldlt().solve(-g);
      const Vec<N> xn = x + step;
      residuals(xn, rp);
      const double cn = rp.squaredNorm();
      if (std::isfinite(cn) && cn < cost) {
        const double gain = cost - cn;
        x = xn;
        r = rp;
        cost = cn;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (gain < 1e-15 * (cost + 1e-30)) return x;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return x;
}

// The algebraic (Kasa) start for a circle (D = 2, x and y of each point) or a sphere
// (D = 3): |p|^2 = 2 c.p + k, linear in (c, k), solved by normal equations on coordinates
// centred on the points' mean (which keeps them well conditioned). False when the points
// do not determine it (on a line for the circle, on a plane for the sphere).
template <int D>
bool KasaFit(const std::vector<Vec3>& points, Vec<D>& centre, double& radius) {
  Vec<D> mean = Vec<D>::Zero();
  for (const Vec3& p : points) mean += p.head<D>();
  mean /= double(points.size());
  Eigen::Matrix<double, D + 1, D + 1> ata = Eigen::Matrix<double, D + 1, D + 1>::Zero();
  Vec<D + 1> atb = Vec<D + 1>::Zero();
  for (const Vec3& p : points) {
    const Vec<D> q = p.head<D>() - mean;
    Vec<D + 1> row;
    row << 2.0 * q, 1.0;
    ata.noalias() += row * row.transpose();
    atb += row * q.squaredNorm();
  }
  const Eigen::LDLT<Eigen::Matrix<double, D + 1, D + 1>> ldlt(ata);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) return false;
  const Vec<D + 1> s = ldlt.solve(atb);
  const double r2 = s(D) + s.template head<D>().squaredNorm();
  if (!std::isfinite(r2) || !(r2 > 0.0)) return false;
  centre = mean + s.template head<D>();
  radius = std::sqrt(r2);
  return true;
}

}  // namespace

CircleFit FitCircle(const std::vector<Vec3>& points) {
  CircleFit fit;
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 3) return fit;
  Vec<2> c;
  double radius = 0.0;
  if (!KasaFit<2>(points, c, radius)) return fit;
  auto residuals = [&](const Vec<3>& v, Eigen::VectorXd& r) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vec3& p = points[static_cast<std::size_t>(i)];
      r(i) = std::hypot(p.x() - v(0), p.y() - v(1)) - v(2);
    }
  };
  Vec<3> x(c(0), c(1), radius);
  x = Minimise<3>(x, points.size(), residuals);
  Eigen::VectorXd r(n);
  residuals(x, r);
  fit = {x.allFinite() && x(2) > 0.0, x(0), x(1), x(2), std::sqrt(r.squaredNorm() / double(n))};
  return fit;
}

SphereFit FitSphere(const std::vector<Vec3>& points) {
  SphereFit fit;
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 4) return fit;
  Vec<3> c;
  double radius = 0.0;
  if (!KasaFit<3>(points, c, radius)) return fit;
  fit.algebraic_centre = c;
  fit.algebraic_radius = radius;
  Vec<4> x;
  x << c, radius;
  auto residuals = [&](const Vec<4>& v, Eigen::VectorXd& r) {
    for (Eigen::Index i = 0; i < n; ++i) {
      r(i) = (points[static_cast<std::size_t>(i)] - v.head<3>()).norm() - v(3);
    }
  };
  x = Minimise<4>(x, points.size(), residuals);
  Eigen::VectorXd r(n);
  residuals(x, r);
  fit.ok = x.allFinite() && x(3) > 0.0;
  fit.centre = x.head<3>();
  fit.radius = x(3);
  fit.rms = std::sqrt(r.squaredNorm() / double(n));
  return fit;
}

CylinderFit FitCylinder(const std::vector<Vec3>& points, const std::vector<Vec3>& normals) {
  CylinderFit fit;
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 6) return fit;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : points) centroid += p;
  centroid /= double(n);
  Vec3 axis0 = Vec3::UnitZ();
  if (normals.size() == points.size()) {
    Mat3 s = Mat3::Zero();
    for (const Vec3& v : normals) s += v * v.transpose();
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(s);
    axis0 = eig.eigenvectors().col(0);  // smallest eigenvalue: the normals avoid the axis
  }
  if (axis0.z() < 0.0) axis0 = -axis0;
  // Parameters: the axis tilted from axis0 by (u, v) along two perpendiculars, the axis
  // point moved from the centroid by (p, q) along the same perpendiculars, the radius.
  const Vec3 e1 = axis0.unitOrthogonal(), e2 = axis0.cross(e1);
  auto axis_of = [&](const Vec<5>& v) { return Vec3(axis0 + v(0) * e1 + v(1) * e2).normalized(); };
  auto point_of = [&](const Vec<5>& v) { return Vec3(centroid + v(2) * e1 + v(3) * e2); };
  auto residuals = [&](const Vec<5>& v, Eigen::VectorXd& r) {
    const Vec3 d = axis_of(v), c = point_of(v);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vec3 w = points[static_cast<std::size_t>(i)] - c;
      r(i) = (w - w.dot(d) * d).norm() - v(4);
    }
  };
  Vec<5> x = Vec<5>::Zero();
  double mean_r = 0.0;
  for (const Vec3& p : points) {
    const Vec3 w = p - centroid;
    mean_r += (w - w.dot(axis0) * axis0).norm();
  }
  x(4) = mean_r / double(n);
  x = Minimise<5>(x, points.size(), residuals);
  Eigen::VectorXd r(n);
  residuals(x, r);
  fit.axis = axis_of(x);
  if (fit.axis.z() < 0.0) fit.axis = -fit.axis;
  const Vec3 c = point_of(x);
  fit.point = c + (centroid - c).dot(fit.axis) * fit.axis;
  fit.radius = x(4);
  fit.rms = std::sqrt(r.squaredNorm() / double(n));
  fit.ok = x.allFinite() && fit.radius > 0.0;
  return fit;
}

}  // namespace tactus::host::model
