// Motion cases for tests and benchmarks, written independently of the generator.
#pragma once

#include <cmath>

#include "common/random.h"
#include "firmware/core/motion/jerk_profile.h"

namespace tactus::testing {

// The textbook minimum time of a rest-to-rest move over distance d > 0.
inline double AnalyticRestToRest(double d, const motion::Limits& l) {
  const double v = l.velocity, a = l.acceleration, j = l.jerk;
  if (v * j >= a * a) {  // the acceleration limit is reached on the way to v_max
    if (d >= v * (v / a + a / j)) return d / v + v / a + a / j;
    if (d >= 2.0 * a * a * a / (j * j)) {
      const double vp = (-a * a / j + std::sqrt(a * a * a * a / (j * j) + 4.0 * a * d)) / 2.0;
      return 2.0 * (vp / a + a / j);
    }
  } else if (d >= 2.0 * v * std::sqrt(v / j)) {  // triangular acceleration reaches v_max
    return d / v + 2.0 * std::sqrt(v / j);
  }
  return 4.0 * std::cbrt(d / (2.0 * j));
}

// Limits spread over orders of magnitude (log-uniform).
inline motion::Limits RandomLimits(Random& random) {
  return {std::exp(random.Uniform(std::log(0.01), std::log(2.0))),
          std::exp(random.Uniform(std::log(0.05), std::log(20.0))),
          std::exp(random.Uniform(std::log(0.5), std::log(500.0)))};
}

// A state inside the limits from which they can be kept: |a| <= a_max, and both v and the
// velocity where a reaches zero (v + a|a|/2j) within +-v_max.
inline motion::State RandomFeasibleState(Random& random, const motion::Limits& l) {
  const double a0 =
      random.Uniform(-1.0, 1.0) * std::fmin(l.acceleration, std::sqrt(2.0 * l.jerk * l.velocity));
  const double stop = a0 * std::fabs(a0) / (2.0 * l.jerk);
  const double low = std::fmax(-l.velocity, -l.velocity - stop);
  const double high = std::fmin(l.velocity, l.velocity - stop);
  return {random.Uniform(-1.0, 1.0), random.Uniform(low, high), a0};
}

}  // namespace tactus::testing
