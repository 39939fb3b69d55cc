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

// A start braking towards a target between its two stops (issue 27): braking harder at once
// stops short of it, letting the acceleration come to zero first and then stopping goes
// beyond. Mirrored at random. False when the drawn limits leave no such case.
inline bool RandomBrakingCase(Random& random, const motion::Limits& l, motion::State& start,
                              double& target) {
  const double sign = random.Uniform() < 0.5 ? -1.0 : 1.0;
  const double a0 = -random.Uniform(0.05, 1.0) * l.acceleration;
  const double v_lo = a0 * a0 / (2.0 * l.jerk);  // v at a = 0 stays >= 0
  if (v_lo >= l.velocity) return false;
  const double v0 = random.Uniform(v_lo, l.velocity);
  const motion::State mirrored{0.0, v0, a0};
  const double hard = motion::Profile::ToVelocity(mirrored, 0.0, l).value().End().position;
  const motion::State at_zero = motion::Integrate(mirrored, l.jerk, -a0 / l.jerk);
  const double soft =
      at_zero.position +
      motion::Profile::ToVelocity({0.0, at_zero.velocity, 0.0}, 0.0, l).value().End().position;
  if (!(soft > hard)) return false;
  const double d = hard + random.Uniform(0.01, 0.99) * (soft - hard);
  start = {random.Uniform(-1.0, 1.0), sign * v0, sign * a0};
  target = start.position + sign * d;
  return true;
}

}  // namespace tactus::testing
