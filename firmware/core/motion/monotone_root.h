// The root of an increasing function on a bracket, for the trajectory generator.
#pragma once

#include <cmath>

namespace tactus::motion {

// Root of f on [lo, hi] with f(lo) <= 0 <= f(hi), f increasing: regula falsi with the
// Illinois modification, bisection when it stalls. 100 steps bound the work; it
// typically ends in 10-20 at relative 1e-15. A hint (the previous cycle's root, when the
// generator re-plans) is tried first as a narrow bracket around it: if the root is there,
// a few steps finish it; if not, the bracket has still shrunk. The answer never depends on
// the hint beyond rounding.
template <typename F>
double IncreasingRoot(F f, double lo, double hi, double flo, double fhi, double hint = -1e300) {
  if (hint > lo && hint < hi) {
    const double delta = 1e-9 * (hi - lo);
    const double a = std::fmax(lo, hint - delta);
    const double fa = f(a);
    if (fa > 0.0) {
      hi = a;
      fhi = fa;
    } else {
      lo = a;
      flo = fa;
      const double b = std::fmin(hi, hint + delta);
      const double fb = f(b);
      if (fb >= 0.0) {
        hi = b;
        fhi = fb;
      } else {
        lo = b;
        flo = fb;
      }
    }
  }
  int side = 0;
  for (int i = 0; i < 100; ++i) {
    double x = (fhi - flo) != 0.0 ? lo - flo * (hi - lo) / (fhi - flo) : 0.5 * (lo + hi);
    if (!(x > lo && x < hi) || i % 8 == 7) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (fx == 0.0) return x;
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

}  // namespace tactus::motion
