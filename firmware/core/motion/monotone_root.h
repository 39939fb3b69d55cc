// The root of an increasing function on a bracket, for the trajectory generator.
#pragma once

#include <cmath>

namespace tactus::motion {

// Root of f on [lo, hi] with f(lo) <= 0 <= f(hi), f increasing: regula falsi with the
// Illinois modification, bisection when it stalls. 100 steps bound the work; it
// typically ends in 10-20 at relative 1e-15. `ftol`: a point where |f| <= ftol is the root
// (the caller's rounding level of f; 0 asks for the bracket to close).
template <typename F>
double IncreasingRoot(F f, double lo, double hi, double flo, double fhi, double ftol = 0.0) {
  int side = 0;
  for (int i = 0; i < 100; ++i) {
    double x = (fhi - flo) != 0.0 ? lo - flo * (hi - lo) / (fhi - flo) : 0.5 * (lo + hi);
    if (!(x > lo && x < hi) || i % 8 == 7) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (std::fabs(fx) <= ftol) return x;
    if (fx < 0.0) {
      lo = x;
      flo = fx;
      if (side == -1) fhi /= 2.0;
      side = -1;
    } else {
      hi = x;
      fhi = fx;
      if (side == 1) flo /= 2.0;
      side = 1;
    }
    if (hi - lo <= 1e-15 * (std::fabs(lo) + std::fabs(hi)) + 1e-300) break;
  }
  return std::fabs(flo) < std::fabs(fhi) ? lo : hi;
}

// The warm start of a re-plan: `hint` (the previous cycle's root of the increasing f)
// narrows the bracket [lo, hi] (f(lo) = flo <= 0; fhi = f(hi), or NaN when hi has not been
// evaluated yet) to within `delta` of the hint. Returns true with `root` when the root
// lies there (two evaluations and usually one step); otherwise the bracket has shrunk to
// the side the root is on, and the caller searches what is left. The answer never depends
// on the hint beyond rounding: the root of an increasing function is unique.
template <typename F>
bool NarrowByHint(F f, double hint, double delta, double ftol, double& lo, double& hi, double& flo,
                  double& fhi, double& root) {
  if (!(hint > lo && hint < hi)) return false;
  const double a = std::fmax(lo, hint - delta);
  const double fa = f(a);
  if (fa > 0.0) {
    hi = a;
    fhi = fa;
    return false;
  }
  lo = a;
  flo = fa;
  const double b = std::fmin(hi, hint + delta);
  const double fb = f(b);
  if (fb < 0.0) {
    lo = b;
    flo = fb;
    return false;
  }
  root = IncreasingRoot(f, a, b, fa, fb, ftol);
  return true;
}

}  // namespace tactus::motion
