// Fixed-size dense linear algebra for the core. Eigen's decompositions instantiate
// blocked paths whose scratch space falls back to the heap on targets without alloca
// (the no-heap link check finds malloc in them), so the few factorisations the core
// needs are written here, for small N, as plain loops.
#pragma once

#include <cmath>

#include "common/math.h"

namespace tactus {

// Cholesky factorisation A = L L^T of a symmetric positive-definite matrix, kept so
// that several right-hand sides can be solved against one factorisation.
template <int N>
class Cholesky {
 public:
  // False when A is not positive definite (a pivot <= 1e-15 of the largest diagonal
  // entry) or not finite; Solve must not be called then.
  [[nodiscard]] bool Factor(const Eigen::Matrix<double, N, N>& a) {
    double largest = 0.0;
    for (int i = 0; i < N; ++i) largest = std::fmax(largest, std::fabs(a(i, i)));
    if (!(largest > 0.0) || !std::isfinite(largest)) return false;
    const double tiny = largest * 1e-15;
    for (int j = 0; j < N; ++j) {
      double pivot = a(j, j);
      for (int k = 0; k < j; ++k) pivot -= l_(j, k) * l_(j, k);
      if (!(pivot > tiny)) return false;
      const double root = std::sqrt(pivot);
      inverse_diagonal_(j) = 1.0 / root;
      for (int i = j + 1; i < N; ++i) {
        double sum = a(i, j);
        for (int k = 0; k < j; ++k) sum -= l_(i, k) * l_(j, k);
        l_(i, j) = sum * inverse_diagonal_(j);
      }
    }
    return true;
  }

  // Overwrites B with A^-1 B.
  template <int K>
  void Solve(Eigen::Matrix<double, N, K>& b) const {
    for (int c = 0; c < K; ++c) {
      for (int i = 0; i < N; ++i) {  // L y = b
        double sum = b(i, c);
        for (int k = 0; k < i; ++k) sum -= l_(i, k) * b(k, c);
        b(i, c) = sum * inverse_diagonal_(i);
      }
      for (int i = N - 1; i >= 0; --i) {  // L^T x = y
        double sum = b(i, c);
        for (int k = i + 1; k < N; ++k) sum -= l_(k, i) * b(k, c);
        b(i, c) = sum * inverse_diagonal_(i);
      }
    }
  }

 private:
  Eigen::Matrix<double, N, N> l_;  // strictly lower part used
  Eigen::Matrix<double, N, 1> inverse_diagonal_;
};

// Solves A X = B for symmetric positive-definite A, in place on B. Returns false (B
// unchanged) when A is not positive definite or not finite.
template <int N, int K>
[[nodiscard]] bool CholeskySolve(const Eigen::Matrix<double, N, N>& a,
                                 Eigen::Matrix<double, N, K>& b) {
  Cholesky<N> factor;
  if (!factor.Factor(a)) return false;
  factor.Solve(b);
  return true;
}

// Eigen-decomposition of a symmetric matrix by cyclic Jacobi rotations:
// A = V diag(values) V^T, values ascending. Converges quadratically; `sweeps` bounds
// the work (10 sweeps are far more than a 10x10 needs to reach rounding level).
template <int N>
void SymmetricEigen(const Eigen::Matrix<double, N, N>& a, Eigen::Matrix<double, N, 1>& values,
                    Eigen::Matrix<double, N, N>& vectors, int sweeps = 12) {
  Eigen::Matrix<double, N, N> m = a;
  vectors.setIdentity();
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    double off = 0.0;
    for (int p = 0; p < N; ++p)
      for (int q = p + 1; q < N; ++q) off += m(p, q) * m(p, q);
    if (!(off > 1e-300)) break;
    for (int p = 0; p < N; ++p) {
      for (int q = p + 1; q < N; ++q) {
        if (m(p, q) == 0.0) continue;
        const double theta = (m(q, q) - m(p, p)) / (2.0 * m(p, q));
        const double t =
            (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (int k = 0; k < N; ++k) {  // columns p, q
          const double mkp = m(k, p), mkq = m(k, q);
          m(k, p) = c * mkp - s * mkq;
          m(k, q) = s * mkp + c * mkq;
        }
        for (int k = 0; k < N; ++k) {  // rows p, q
          const double mpk = m(p, k), mqk = m(q, k);
          m(p, k) = c * mpk - s * mqk;
          m(q, k) = s * mpk + c * mqk;
        }
        for (int k = 0; k < N; ++k) {
          const double vkp = vectors(k, p), vkq = vectors(k, q);
          vectors(k, p) = c * vkp - s * vkq;
          vectors(k, q) = s * vkp + c * vkq;
        }
      }
    }
  }
  values = m.diagonal();
  for (int i = 1; i < N; ++i) {  // insertion sort, ascending, columns follow
    for (int j = i; j > 0 && values(j) < values(j - 1); --j) {
      std::swap(values(j), values(j - 1));
      vectors.col(j).swap(vectors.col(j - 1));
    }
  }
}

}  // namespace tactus
